# Monte Carlo risk analysis of the 5000 m mining riser after Wang, Zhou & Hu, "Monte Carlo-based
# risk analysis of deep-sea mining risers under vessel-riser coupling effects", J. Mar. Sci. Eng.
# 13(9) 1663, 2025: the riser, water and criteria of cases/mining-riser-5000m.yaml, their Table 7
# random variables, 10,000 Latin-hypercube samples of the frequency-domain analysis, their
# Table 9 API RP 2RD limits. Run: riser batch cases/mining-riser-5000m-risk.yaml
#
# From the paper (Table 7; transcribed in docs/data/wang2025-mining-riser.md section 4):
# - Hs ~ Weibull(scale 3.5 m, shape 2) truncated to [0.5, 15] m;
# - Tp = 1.1 Hs + N(0, 1) s clipped to [4, 18] s, as printed (most samples sit at the 4 s bound);
# - wave direction uniform on [0, 360) deg, in the rank correlations as its cos and sin;
# - surface current triangular on [0.1, 2] m/s; current aligned with the waves (their sec. 3.3);
# - wind left out (not a case key; their Table 11 leaves it out too).
# Chosen here (the paper does not give them):
# - the triangular mode of the current: 1.0 m/s, the paper's baseline surface current (sec.
#   4.1.2) taken as the most likely value (mean 1.03 m/s);
# - VESSEL MOTION: Wang et al. computed their vessel's RAOs with AQWA but published no numbers.
#   mining-riser-5000m-raos.nc holds Capytaine RAOs (radiation, diffraction, hydrostatics) of a
#   227 x 40 x 13.2 m BOX with the vessel's 68,000 t (their Table 2) and their radii of gyration
#   (0.34 B, 0.25 L, 0.26 L, their sec. 3.2); KG 11.0 m and 5 % of critical roll damping are
#   assumptions. Written by cases/capytaine_mining_raos.py (sources in its docstring); a box
#   stand-in for their MPV hull, not their RAOs. Without a moving vessel the hanging riser has
#   no dynamic tension at all and the tension would not depend on Hs or Tp. The RAO origin is
#   the riser's hang-off point (a moonpool at midships; the 5 m height of the hang-off above the
#   waterline is left out of the lever arm);
# - per-sample frequency-domain settings (docs/monte-carlo.md; the convergence check is
#   `python benchmarks/monte_carlo_mining.py --convergence`): 40 JONSWAP components, a graded
#   mesh of 54 elements (0.625 m over the top 10 m, 2.5 m over the bottom 10 m, growing by 1.7
#   per element to 300 m) and a drag-linearisation tolerance of 1e-3. Over 24 samples of the
#   design, against 0.156 m elements at the ends and 200 components, the maxima of effective
#   tension, von Mises stress and top angle agree within 0.1 % and the bending moment within
#   3 %. The bending moment needs the fine top elements: the short waves of the many
#   Tp = 4 s samples load the riser within a metre or two of MWL.
name: Deep-sea mining riser 5000 m, Monte Carlo risk (Wang, Zhou & Hu 2025)
description: >
  5000 m rigid mining riser (244 x 20 mm P110 pipe) with a 20 t buffer at its free lower end,
  hanging from a box-shaped vessel with Capytaine RAOs; Wang, Zhou & Hu's (2025) Table 7 sea states and
  currents sampled 10,000 times (Latin hypercube) through the frequency-domain analysis, API RP
  2RD limits of their Table 9.
environment:
  water_depth: 5000
  water_density: 1030
  current:
    heading: 0
    profile: {type: power_law, surface_speed: 1.0, exponent: 0.142857142857}
  waves: {type: jonswap, height: 6.0, period: 10.0, heading: 0, components: 40, seed: 1}
  seabed: {stiffness: 100 kN/m/m}
vessel:
  motion:
    type: rao
    hang_off: [0.0, 0.0, 0.0]
    raos: {file: mining-riser-5000m-raos.nc}
riser:
  top: {elevation: 5.0, connection: pinned}
  bottom: {connection: free}
  contents_density: 1030
  bottom_mass: 20 te
  bottom_mass_volume: 2.5
  bottom_mass_added_mass_coefficient: 1.0
  sections:
    - name: P110 pipe 244 x 20
      length: 5000
      outer_diameter: 244 mm
      inner_diameter: 204 mm
      youngs_modulus: 2.12e8 kPa
      density: 7850
      mass_per_length: 127.0
      yield_strength: 758 MPa
      drag_coefficient: 1.2
      added_mass_coefficient: 1.0
analyses:
  # per-sample settings, checked against 0.156 m elements and 200 components (see the header)
  frequency_domain:
    methods: [fe]
    element_length: 300.0
    refine:
      - {from: 0, to: 10, element_length: 0.625}      # the top, in air and the wave zone
      - {from: 4990, to: 5000, element_length: 2.5}   # above the buffer
    growth: 1.7
    tolerance: 1.0e-3
  monte_carlo:
    samples: 10000
    seed: 1
    sampler: lhs
    analysis: frequency_domain
    variables:
      environment.waves.height: {distribution: weibull, scale: 3.5, shape: 2.0, bounds: [0.5, 15], label: Hs}
      environment.waves.period: {expression: "1.1 * Hs + normal(0, 1)", bounds: [4, 18], label: Tp}
      environment.waves.heading: {distribution: uniform, low: 0, high: 360, direction: true, label: X}
      environment.current.profile.surface_speed: {distribution: triangular, low: 0.1, mode: 1.0, high: 2.0, label: Vc}
      # the current flows with the waves (Wang et al. sec. 3.3): a copy, not an input
      environment.current.heading: {expression: "X", label: current_heading, sensitivity: false}
    responses:
      - {key: max_effective_tension_kN, limit: criteria, name: effective_tension}
      - {key: max_bending_moment_kNm, limit: criteria, name: bending_moment}
      - {key: max_von_mises_stress_MPa, limit: criteria, name: von_mises_stress}
      - {key: max_top_angle_deg, name: top_angle}
# Wang et al. (2025) sec. 3.4: API RP 2RD, normal operating (C_f = 1.0); the limits are their
# Table 9 (7112 kN, 368 kN m, 505 MPa).
criteria:
  api_rp_2rd: {design_case: operating}
