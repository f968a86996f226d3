# Reproducer of issue 13 (too-coarse default meshes): a 1015 m top-tensioned riser, 16 in x
# 1 in X-65, in 1000 m of water, a stiff flex joint at the vessel (the top, 15 m above MWL)
# and a fixed wellhead (a stress joint taken as rigid). Effective tension about 1.6 MN at the
# top, so the boundary-layer length sqrt(EI / T) there is about 8.5 m: the old 100-element
# default (10 m elements) misses the top moment. Assumed data (not a field case); used by
# tests/verification/test_mesh_defaults.py for mesh convergence only.
name: TTR 1015 m, top flex joint (mesh-convergence reproducer)
environment:
  water_depth: 1000
  water_density: 1025
  current:
    heading: 0
    profile: {type: linear, surface_speed: 1.0, seabed_speed: 0.2}
  waves: {type: regular, height: 8.0, period: 11.0, heading: 0}
vessel:
  offset: 20.0
  offset_heading: 0
  motion:
    type: harmonic
    period: 11.0
    surge: {amplitude: 1.5, phase: 90}
riser:
  top_tension: 2800 kN
  top: {elevation: 15.0, connection: flex_joint, rotational_stiffness: 300 kN*m/deg}
  bottom: {connection: flex_joint, rotational_stiffness: 50 kN*m/deg}
  contents_density: 800
  sections:
    - name: riser joints
      length: 1015
      outer_diameter: 16 in
      inner_diameter: 14 in
      mass_per_length: 250
      drag_diameter: 0.45
      drag_coefficient: 1.0
      yield_strength: 448 MPa
analyses:
  static: {}
  frequency_domain: {methods: [fe]}
  time_domain: {duration: 60}
criteria:
  api_rp_2rd: {design_case: operating}
