# Steel catenary riser (SCR) from a semisubmersible in 1500 m of water: a design-style case of
# this project (no published design is reproduced), set up the way a riser engineer would start
# one. docs/cases.md lists where every number comes from ([R] read in a source, [I] chosen).
#
# Pipe [R]: 10 in nominal, 10.75 in (273.05 mm) OD x 0.875 in (22.225 mm) wall, API 5L X65,
#   SMYS 65 ksi (448 MPa) and SMTS 77 ksi (531 MPa), steel 7850 kg/m3, E 207 GPa. Fabrication
#   tolerance 12.5 % of the wall (API 5L, seamless pipe) and a 3 mm internal corrosion
#   allowance [I]: the strength checks take the corroded wall, weight and buoyancy the nominal.
#   No coating and no strakes are modelled [I] (a real SCR has a 3LPP or insulation coating,
#   which adds weight and buoyancy, and strakes on its upper part against VIV).
# Contents [I]: live crude at 700 kg/m3; operating pressure 15 MPa and design pressure 25 MPa
#   at the hang-off (the incidental pressure is DNV-ST-F201's 1.1 x design); the contents' head
#   adds below. No temperature: a catenary is free to grow, so the thermal expansion of a hot
#   line changes its shape slightly but adds no effective tension.
# Hang-off [I]: a flex joint on the pontoon 20 m below MWL, 20 kN m/deg (within the range of
#   public example models; no published SCR flex-joint stiffness was used), static hang-off
#   angle 12 deg from the vertical (riser.top.angle: the case layer solves the top tension and
#   the layback by the elastic catenary, docs/lumped_mass.md). The anchor lies on the sea bed
#   along +x (azimuth 0).
# Length [I]: 2150 m, so that about 320 m lie on the sea bed beyond the static touch-down point
#   (s = 1830 m); the line ends at a pinned anchor (the flowline's PLET, held in place).
# Sections and S-N curves (DNV-RP-C203, seawater with CP, SCF 1.2 on every girth weld [I]):
#   a 5 m forged flex-joint extension on C1 (machined forging, no weld); the catenary's girth
#   welds on E (welded from one side, typical of line-pipe girth welds); the touch-down zone
#   (s = 1600 to 2050 m) on D (girth welds with controlled hi-lo and root quality, the usual
#   specification where an SCR's fatigue is decided); the flowline beyond on E.
# Sea bed [I]: soft clay as a linear spring of 100 kN/m/m (the order of the secant stiffness of
#   a soft clay under a pipe of this size, DNV-RP-F114 sec. 4) with about critical damping,
#   2 sqrt(k m) = 9500 N s/m/m for the 226 kg/m with contents and added mass; no friction (the
#   solver's statics are frictionless, and the bed's lateral resistance matters little for the
#   in-plane motion of a head-sea catenary).
# VESSEL MOTION: ILLUSTRATIVE RAOs, NOT A REAL VESSEL. scr-semi-1500m-raos.csv is a four-column
#   semisubmersible (16 m columns 70 m apart, 30 m draught, heave natural period 20 s, heave
#   cancellation near 17.5 s) under Froude-Krylov loading with pontoon added mass, written by
#   cases/illustrative_semi_raos.py; surge and sway follow the water particles, roll, pitch and
#   yaw are left at zero, so the hang-off (taken at the RAO origin) moves with the translations.
# Sea states [I]: the case's own sea is the largest cell of a four-cell scatter diagram of
#   head seas travelling from the anchor toward the vessel (heading 180 deg), JONSWAP with the
#   DNV-RP-C205 gamma, 60 components; the diagram lumps an assumed operating year into four
#   cells (probabilities of the cells, calms folded into the smallest). No current.
# Fatigue [I]: DFF 10 (DNV-ST-F201 safety class high, and API RP 2RD for a riser that cannot be
#   inspected), 25-year design life.
# Design checks: DNV-ST-F201 safety class high (in operation within the platform zone) and
#   API RP 2RD operating, on the lumped-mass envelope of the case's own sea state.
#
# Run time: about 50 s on a 2-core machine (one 600 s simulation per scatter cell, the first
#   60 s a ramp, 0.1 s steps, 20 m segments graded by 1.3 to 2.5 m over the touch-down zone
#   and 2 m at the flex joint, 198 segments in all). A design run uses
#   3-hour records (or several seeds) per cell (docs/lumped_mass.md: one 600 s window of a
#   random sea scatters by +20 / -25 % in damage), a scatter diagram of tens of cells and
#   headings, 1-2 m segments over the touch-down zone, the extreme (100-year) storm for the
#   design checks with near, far and cross offsets, and the vessel's real RAOs.
# Offsets: vessel.offsets is left out here. Under a load-case set every analysis, the fatigue
#   included, runs once per offset: three times the run time, and a fatigue life per offset
#   (the life of a vessel held at that offset for 25 years) instead of the weighted life of a
#   design. The offsets belong in the storm's design checks: scr-semi-1500m-offsets.yaml.
name: Steel catenary riser, 10 in, from a semisubmersible in 1500 m
description: >
  10.75 in x 0.875 in X65 steel catenary riser carrying crude at 15 MPa, hung off a flex joint
  on a semisubmersible 20 m below MWL at 12 deg in 1500 m of water, 2150 m long with about
  320 m on a soft-clay sea bed. Lumped-mass statics and dynamics on a graded mesh, the
  touch-down zone fatigue over a four-cell scatter diagram of head seas (ILLUSTRATIVE semi
  RAOs), DNV-ST-F201 and API RP 2RD checks.
environment:
  water_depth: 1500
  water_density: 1025
  waves: {type: jonswap, height: 4.5, period: 11.0, heading: 180, components: 60, seed: 3}
  seabed: {stiffness: 1.0e5, damping: 9500, friction: 0.0}
vessel:
  motion:
    type: rao
    hang_off: [0.0, 0.0, 0.0]
    raos: {file: scr-semi-1500m-raos.csv}
riser:
  top: {elevation: -20, connection: flex_joint, rotational_stiffness: 20 kN*m/deg, angle: 12, azimuth: 0}
  bottom: {connection: pinned}
  contents_density: 700
  internal_pressure: 15 MPa
  design_pressure: 25 MPa
  sections:     # one pipe; the sections differ only in their S-N curve
    - {name: forged flex-joint extension, length: 5,
       outer_diameter: 10.75 in, wall_thickness: 0.875 in, youngs_modulus: 207 GPa,
       density: 7850, yield_strength: 448 MPa, drag_coefficient: 1.0,
       added_mass_coefficient: 1.0, corrosion_allowance: 3 mm, fabrication_tolerance: 0.125,
       sn_curve: C1}
    - {name: catenary girth welds, length: 1595,
       outer_diameter: 10.75 in, wall_thickness: 0.875 in, youngs_modulus: 207 GPa,
       density: 7850, yield_strength: 448 MPa, drag_coefficient: 1.0,
       added_mass_coefficient: 1.0, corrosion_allowance: 3 mm, fabrication_tolerance: 0.125,
       sn_curve: E}
    - {name: touch-down zone girth welds, length: 450,
       outer_diameter: 10.75 in, wall_thickness: 0.875 in, youngs_modulus: 207 GPa,
       density: 7850, yield_strength: 448 MPa, drag_coefficient: 1.0,
       added_mass_coefficient: 1.0, corrosion_allowance: 3 mm, fabrication_tolerance: 0.125,
       sn_curve: D}
    - {name: flowline on the sea bed, length: 100,
       outer_diameter: 10.75 in, wall_thickness: 0.875 in, youngs_modulus: 207 GPa,
       density: 7850, yield_strength: 448 MPa, drag_coefficient: 1.0,
       added_mass_coefficient: 1.0, corrosion_allowance: 3 mm, fabrication_tolerance: 0.125,
       sn_curve: E}
analyses:
  properties: {elements: 215}
  lumped_mass:
    element_length: 20
    refine:
      - {from: 0, to: 10, element_length: 2.0}         # the flex joint's bending
      - {from: 1740, to: 1940, element_length: 2.5}    # touch-down zone (static TDP s = 1830 m)
    growth: 1.3
    duration: 600
    ramp_duration: 60
    time_step: 0.1
fatigue:
  environment: seawater_cp
  scf: 1.2
  design_fatigue_factor: 10
  design_life: 25
  scatter_diagram:
    - [1.5, 7.0, 0.50, 180]
    - [2.5, 8.5, 0.32, 180]
    - [3.5, 10.0, 0.14, 180]
    - [4.5, 11.0, 0.04, 180]
criteria:
  dnv_st_f201: {safety_class: high, tensile_strength: 531 MPa}
  api_rp_2rd: {design_case: operating}
