# 21 in marine drilling riser from a dynamically positioned drill ship in 1500 m of water,
# 14 ppg mud, heave-compensated (direct-acting) tensioner, flex joints at both ends.
#
# Where the data come from (see docs/cases.md for the arithmetic):
# - main tube 21 in x 0.875 in wall, X-80 (552 MPa), 75 ft joints: Cameron LoadKing riser
#   manual (21.00 OD x .875 wall, 75 ft) and the Flexcom Example A01 deep-water drilling riser;
# - auxiliary lines two 6.75 x 4.5 in choke/kill (Cameron), a 5 x 4 in booster (Oil & Gas
#   Journal 1997, Cameron RF riser), two 2.875 in hydraulic lines (Dril-Quip 2007 study); their
#   steel, the connectors and clamps and the 14 ppg mud in the auxiliary bores are in
#   mass_per_length (so mass_per_length holds for 14 ppg only);
# - 50 in buoyancy modules (foam 385 / 435 kg/m3 for the 3000 ft / 5000 ft classes), 88 %
#   coverage: assumed; a buoyant 75 ft joint then weighs 23 t in air ("roughly 20 tonnes" per
#   joint for Seadrill West Mira);
# - stack-up: bare joints below the telescopic joint and above the LMRP, buoyant joints between,
#   as usual practice (API RP 16Q); the LMRP and BOP (300 t, Deepwater Horizon stack ~650,000 lb)
#   sit below the lower flex joint, which is the bottom end here;
# - flex-joint stiffness 20 kN*m/deg (upper) and 40 kN*m/deg (lower): PLACEHOLDERS, no published
#   value was found; run a sensitivity before relying on flex-joint angles;
# - top tension 7000 kN = tensioner setting 6895 kN (at the tension ring) + inner barrel weight:
#   the API RP 16Q minimum computed by riser from these sections is 6700 kN (f_wt 1.05,
#   f_bt 0.96, N = 6, n = 1, Rf = 0.96; the hand figure of docs/cases.md, 6280 kN, books the
#   auxiliary-line mud in the mud term rather than in the joint mass), so 6600 kN would fail;
# - tensioner stiffness 80 kN/m: 10 % of the setting over half a 50 ft stroke (assumed);
# - Cd 1.2 on bare joints with auxiliary lines (0.84 m), 1.0 on the smooth modules (1.27 m).
# The environment is an assumed operating case: a 0.6 m/s surface current (linear to 0.1 m/s
# at the sea bed), the vessel held 5 m up-current to centre the flex-joint angles, Hs 4 m sea.
name: Drill ship 21 in drilling riser, 1500 m, 14 ppg
description: >
  21 in x 0.875 in X-80 drilling riser with bare and buoyant joints from a drill ship in 1500 m
  of water, 14 ppg mud to the flowline, linear heave-compensated tensioner, flex joints at both
  ends. Joint data from public catalogue sources; flex-joint stiffnesses are placeholders.
environment:
  water_depth: 1500
  water_density: 1025
  current:
    heading: 0
    profile: {type: linear, surface_speed: 0.6, seabed_speed: 0.1}
  waves: {type: jonswap, height: 4.0, period: 10.0, heading: 0, components: 200, seed: 7}
vessel:
  offset: 5.0
  offset_heading: 180
  tensioner: {type: linear, stiffness: 8.0e4}
riser:
  top_tension: 7000 kN
  top: {elevation: 17.0, connection: flex_joint, rotational_stiffness: 20 kN*m/deg}
  bottom: {elevation: -1482.5, connection: flex_joint, rotational_stiffness: 40 kN*m/deg}
  contents_density: 14 ppg
  sections:
    - name: inner barrel and upper flex joint
      length: 14.0
      outer_diameter: 0.5334
      inner_diameter: 0.48895
      mass_per_length: 450.0
      drag_diameter: 0.60
      drag_coefficient: 1.2
      yield_strength: 552 MPa
    - name: outer barrel and tension ring
      length: 12.84
      outer_diameter: 0.6096
      inner_diameter: 0.48895
      mass_per_length: 3400.0
      buoyancy_diameter: 0.750
      drag_diameter: 1.00
      drag_coefficient: 1.2
      yield_strength: 552 MPa
    - name: termination pup 25 ft
      length: 7.62
      outer_diameter: 0.5334
      inner_diameter: 0.48895
      mass_per_length: 703.5
      buoyancy_diameter: 0.6228
      drag_diameter: 0.84
      drag_coefficient: 1.2
      yield_strength: 552 MPa
    - name: bare joints (3)
      length: 68.58
      outer_diameter: 0.5334
      inner_diameter: 0.48895
      mass_per_length: 703.5
      buoyancy_diameter: 0.6228
      drag_diameter: 0.84
      drag_coefficient: 1.2
      yield_strength: 552 MPa
    - name: buoyant joints 3000 ft class (24)
      length: 548.64
      outer_diameter: 0.5334
      inner_diameter: 0.48895
      mass_per_length: 1046.3
      buoyancy_diameter: 1.2051
      drag_diameter: 1.27
      drag_coefficient: 1.0
      yield_strength: 552 MPa
    - name: buoyant joints 5000 ft class (31)
      length: 708.66
      outer_diameter: 0.5334
      inner_diameter: 0.48895
      mass_per_length: 1087.9
      buoyancy_diameter: 1.2051
      drag_diameter: 1.27
      drag_coefficient: 1.0
      yield_strength: 552 MPa
    - name: bare joints (6)
      length: 137.16
      outer_diameter: 0.5334
      inner_diameter: 0.48895
      mass_per_length: 703.5
      buoyancy_diameter: 0.6228
      drag_diameter: 0.84
      drag_coefficient: 1.2
      yield_strength: 552 MPa
    - name: lower flex joint body and riser adapter
      length: 2.0
      outer_diameter: 0.5334
      inner_diameter: 0.48895
      mass_per_length: 2700.0
      buoyancy_diameter: 0.8228
      drag_diameter: 1.20
      drag_coefficient: 1.0
      yield_strength: 552 MPa
analyses:
  properties: {element_length: 5.0}
  static: {}
  natural_frequency:
    methods: [fe, kirk, galerkin]
    modes: 20
    element_length: 5.0
    galerkin_terms: 20
    # tensioner setting +- 10 % and more: periods change with the vessel's heave (Moghiseh et al.)
    sweep: {top_tensions: [6300 kN, 6700 kN, 7000 kN, 7300 kN, 7700 kN]}
    mds: true
  frequency_domain: {methods: [fe], element_length: 5.0}
  # the same JONSWAP sea in the time domain: 10 minutes after a 20 s ramp (a 3-hour storm is
  # the default duration of a random sea; shortened here to keep the regression run quick)
  # the wave zone meshed at 1.25 m (the elements grow back to 5 m below): the beam elements'
  # nodal moment converges slowly just below MWL (docs/time_domain.md)
  time_domain:
    element_length: 5.0
    refine: [{from: 0, to: 60, element_length: 1.25}]
    duration: 620
  # operability envelope (watch circle): offsets to 6 % of the water depth both ways along the
  # current, the current profile scaled from 0 to 1.5 times its 0.6 m/s; the API RP 16Q limits
  # of the criteria block below (2 deg mean, 4 deg maximum flex-joint angles, 0.40 yield)
  operability:
    element_length: 5.0
    max_offset: 6.0
    offset_points: 25
    current_speeds: [0.0, 0.15, 0.3, 0.45, 0.6, 0.75, 0.9]
    iso_angles: [1, 2, 3, 4]
# Design checks: API RP 16Q connected drilling with f_wt 1.05, f_bt 0.96, N = 6, n = 1,
# R_f 0.96 as in docs/cases.md; buoyancy on the two buoyant sections with the length-weighted
# foam density 413 kg/m3 (385 / 435); the choke, kill and booster mud is in mass_per_length,
# so A_i is the main bore; the minimum tension counts the riser below the tension ring
# (z = +3 m) and is compared with the effective tension there (6895 kN, the tensioner
# setting). API RP 2RD operating; DNV-ST-F201 normal class, X-80 SMTS 621 MPa.
criteria:
  api_rp_16q:
    mode: drilling
    reduction_factor: 0.96
    buoyancy_density: 413
    buoyancy_sections: ["buoyant joints 3000 ft class (24)", "buoyant joints 5000 ft class (31)"]
    slip_ring_elevation: 3.0   # the tension ring on the outer barrel (top of section 2)
    bare_buoyancy_diameter: 0.6228   # pipe plus auxiliary lines, as the bare joints
  api_rp_2rd: {design_case: operating}
  dnv_st_f201: {safety_class: normal, tensile_strength: 621 MPa}
# Fatigue of the riser joints' girth welds: DNV-RP-C203 E curve in
# seawater with cathodic protection, SCF 1.2 at the girth welds and DFF 3 for inspectable
# drilling-riser joints (standards.md 3.5, riser fatigue practice), 20-year design life. The
# scatter diagram is an assumed, coarse operating-season diagram (Hs [m], Tp [s], probability;
# waves along the current); each sea state is one frequency-domain solve and one 10-minute
# time-domain simulation (rainflow counting); the shorter life governs.
fatigue:
  sn_curve: E
  environment: seawater_cp
  scf: 1.2
  design_fatigue_factor: 3
  design_life: 20
  method: rainflow   # time domain: rainflow counting; frequency domain: Dirlik stands for it
  scatter_diagram:
    - [1.0, 7.0, 0.30]
    - [2.0, 8.5, 0.35]
    - [3.0, 10.0, 0.20]
    - [4.0, 11.0, 0.10]
    - [5.5, 12.5, 0.05]
