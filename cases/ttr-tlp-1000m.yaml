# Top-tensioned production riser (TTR) on a tension-leg platform (TLP) in 1000 m of water.
#
# A design-style case of this project (no published source; docs/cases.md says where every
# number comes from):
# - 10.75 in x 0.75 in API 5L X80 production joints (SMYS 555 MPa, SMTS 625 MPa), a heavier
#   11.75 in x 1.25 in tension joint through the splash zone at the top, and a 20 m tapered
#   forged-steel stress joint above the wellhead (10.75 in x 0.75 in at its top, 14.75 in x
#   2.75 in at the wellhead; the bore stays 9.25 in). Pinned at the tensioner ring 15 m above
#   MWL, fixed at the wellhead on the sea bed.
# - Oil at 800 kg/m**3 and 70 degC; 20 MPa operating at the top, 5000 psi (34.5 MPa) design
#   and shut-in pressure (the closed-in tubing head pressure); 3 mm corrosion allowance and
#   12.5 % fabrication tolerance on every wall (API 5L seamless). S-N curves per section (F1
#   girth welds, C1 machined stress joint) are kept for a fatigue block; this storm case has
#   none.
# - A linear hydraulic tensioner, 100 kN/m, +/- 3.5 m stroke; its stiffness in series with the
#   pipe restrains the thermal and end-cap growth.
# - TLP with 960 m tendons; near, far and cross offsets of 6 % of the depth (60 m) as one
#   load-case set; set-down l - sqrt(l^2 - x^2).
# - Storm: a 22 m / 14 s regular design wave with a loop-current-like profile; the TLP's
#   wave-frequency surge and heave at the hang-off are ILLUSTRATIVE harmonic amplitudes (no
#   published RAOs of a TLP in this repository).
name: Production TTR 10.75 in on a TLP, 1000 m
description: >
  10.75 in x 0.75 in X80 top-tensioned production riser on a tension-leg platform in 1000 m of
  water: oil at 20 MPa and 70 degC against a linear tensioner, tension joint and tapered stress
  joint, near/far/cross offsets with TLP set-down, a storm wave with the platform's surge and
  heave; statics, natural frequencies, frequency and time domain, API RP 2RD, DNV-ST-F201 and
  the tensioner stroke.
environment:
  water_depth: 1000
  water_density: 1025
  current:
    heading: 0
    profile:
      type: table
      points: [[0, 1.2], [100, 1.0], [300, 0.5], [600, 0.2], [1000, 0.1]]
  waves: {type: regular, height: 22.0, period: 14.0, heading: 0}
vessel:
  offsets: {near: 6%, far: 6%, cross: 6%}
  tlp: {tendon_length: 960.0}
  tensioner: {type: linear, stiffness: 100 kN/m, stroke_limit: 3.5}
  motion:
    type: harmonic
    period: 14.0
    surge: {amplitude: 6.0, phase: 90}
    heave: {amplitude: 0.15, phase: 0}
riser:
  top_tension: 1500 kN
  top: {elevation: 15.0, connection: pinned}
  bottom: {elevation: -1000.0, connection: fixed}
  contents_density: 800
  contents_temperature: 70 degC
  internal_pressure: 20 MPa
  design_pressure: 5000 psi
  shut_in_pressure: 5000 psi
  sections:
    - name: tension joint
      length: 30.0
      outer_diameter: 11.75 in
      wall_thickness: 1.25 in
      yield_strength: 555 MPa
      corrosion_allowance: 3 mm
      fabrication_tolerance: 0.125
      sn_curve: F1
    - name: production joints
      length: 965.0
      outer_diameter: 10.75 in
      wall_thickness: 0.75 in
      yield_strength: 555 MPa
      corrosion_allowance: 3 mm
      fabrication_tolerance: 0.125
      sn_curve: F1
    - name: stress joint
      length: 20.0
      outer_diameter: 10.75 in
      wall_thickness: 0.75 in
      taper: {outer_diameter: 14.75 in, wall_thickness: 2.75 in}
      yield_strength: 555 MPa
      corrosion_allowance: 3 mm
      fabrication_tolerance: 0.125
      sn_curve: C1
analyses:
  properties: {}
  static: {}
  natural_frequency: {modes: 10}
  frequency_domain: {methods: [fe]}
  time_domain: {}
# Design checks: API RP 2RD's extreme case (the design environment with the design pressure,
# C_f 1.2); DNV-ST-F201 safety class high (a production riser near a manned platform) with
# X80's SMTS and the C-Mn temperature derating at 70 degC (none to 50 degC, 30 MPa at 100 degC,
# linear between: 12 MPa).
criteria:
  api_rp_2rd: {design_case: extreme}
  dnv_st_f201:
    safety_class: high
    tensile_strength: 625 MPa
    yield_derating: 12 MPa
    tensile_derating: 12 MPa
