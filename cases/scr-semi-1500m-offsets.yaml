# The SCR of scr-semi-1500m.yaml (same pipe, contents, hang-off and sea bed; sources there and in
# docs/cases.md) in a storm with the vessel at near, far and cross offsets as one load-case set
# (vessel.offsets): every analysis runs once per offset, and the design checks name the
# governing offset. Kept apart from the fatigue case, whose life belongs to the mean position.
#
# Chosen here [I]:
# - offsets 5 % of the water depth (75 m) near (toward the anchor, where the sag bend
#   tightens), far (away from it, where the top tension rises) and cross (+90 deg): the order
#   of an intact-mooring design offset of a semisubmersible;
# - the storm: JONSWAP Hs 8 m, Tp 13 s from the anchor side (heading 180 deg), 60 components,
#   no current, on the same ILLUSTRATIVE semi RAOs (scr-semi-1500m-raos.csv: NOT A REAL VESSEL);
# - a short window for the regression suite: 240 s after a 60 s ramp per offset, 20 m segments
#   graded to 5 m over the touch-down zones of the three offsets (s = 1700 to 1960 m). A design
#   run uses a 3-hour storm (or several seeds and an extreme-value fit) per offset, 1 to 2 m
#   segments at the touch-down zone and the damaged-mooring offsets as well.
name: Steel catenary riser, 10 in, 1500 m, near/far/cross offsets in a storm
description: >
  The 10.75 in x 0.875 in X65 SCR of scr-semi-1500m.yaml at 12 deg from a semisubmersible in
  1500 m, in an Hs 8 m / Tp 13 s storm with the vessel at near, far and cross offsets of 5 % of
  the depth as one load-case set (ILLUSTRATIVE semi RAOs); DNV-ST-F201 and API RP 2RD name the
  governing offset.
environment:
  water_depth: 1500
  water_density: 1025
  waves: {type: jonswap, height: 8.0, period: 13.0, heading: 180, components: 60, seed: 5}
  seabed: {stiffness: 1.0e5, damping: 9500, friction: 0.0}
vessel:
  offsets: {near: 5%, far: 5%, cross: 5%}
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
      - {from: 1700, to: 1960, element_length: 5.0}    # touch-down zones of the three offsets
    growth: 1.3
    duration: 300
    ramp_duration: 60
    time_step: 0.1
criteria:
  dnv_st_f201: {safety_class: high, tensile_strength: 531 MPa}
  api_rp_2rd: {design_case: operating}
