# Kirk, Etok & Cooper (1979) Table 2: natural periods of the Table 1 riser (API Bulletin 2J case
# 500-20-1 pipe) at tension ratio T_r = 1 (top tension = effective weight of the riser, so the
# effective tension falls to zero at the bottom ball joint), water depth = riser length = 700 ft.
# Pipe and fluids as cases/api2j-500-20-1.yaml: 16 x 14.75 in, 172.42 lb/ft in air, mud
# 89.8 lb/ft3, water 64.0 lb/ft3, added mass Ca = 1.0 on the 16 in pipe (the assumption that
# reproduces the paper's eq B9 column to 0.15 %; docs/natural_frequency.md).
# The case's own top tension is the Table 1 value; the comparisons run at T_r = 1.
name: Kirk et al. (1979) Table 2, 700 ft, T_r = 1
environment:
  water_depth: 700 ft
  water_density: 64.0 lb/ft**3
riser:
  top_tension: 1.927e5 lbf
  top: {elevation: 0.0, connection: pinned}
  bottom: {connection: pinned}
  contents_density: 89.8 lb/ft**3
  sections:
    - name: riser joints
      length: 700 ft
      outer_diameter: 16 in
      inner_diameter: 14.75 in
      youngs_modulus: 30e6 psi
      mass_per_length: 172.42 lb/ft
      drag_diameter: 26 in
      drag_coefficient: 1.10
      added_mass_coefficient: 1.0
analyses:
  natural_frequency:
    methods: [fe, kirk, galerkin, rayleigh_ritz, power_series]
    modes: 4
    galerkin_terms: 4
    galerkin_coupling: kirk
    references:
      - name: frobenius
        source: Kirk et al. (1979) Table 2, 700 ft, exact natural period (Frobenius)
        tension_ratio: 1.0
        methods: [fe, power_series]
        periods: [20.29, 8.81, null, 3.38]
        note: The printed mode 3 value, 5.90 s, is out of sequence with its neighbours (a misprint; docs/standards.md section 4.2) and is not compared.
      - name: eq_8
        source: Kirk et al. (1979) Table 2, 700 ft, approximate natural period (eqn 8)
        tension_ratio: 1.0
        methods: [galerkin, kirk]
        periods: [17.26, 8.27, 5.00, 3.34]
        note: Reproduced by Kirk's eq 13 with the E(m, n) term left out (galerkin, 4 terms, galerkin_coupling kirk); eq 8 itself gives a mode 1 period 2.8 to 4.0 % longer.
      - name: eq_b9
        source: Kirk et al. (1979) Table 2, 700 ft, approximate natural period (eqn B9)
        tension_ratio: 1.0
        methods: [rayleigh_ritz]
        periods: [19.86, 8.95, 5.26, 3.45]
