# The default robustness study of the MR damper suspension (mrdamper robust; docs/robustness.md).
#
# Every distribution is centred on the variant's own value (optimized, thesis, robust, ...); the
# spreads below are what manufacturing, the fluid supplier and the vehicle give. A +/- tolerance
# is read as +/- 3 sigma (a capable process, Cp = 1). The band widths are those of the size ranges
# of the optimized design (piston diameter 58.7 mm, bore 62.2 mm, core diameter 49.8 mm, L 15.9 mm,
# t 8.9 mm) and of the robust one (59.3, 62.6, 51.1, 14.2 and 9.1 mm; tests/robust check both);
# a design in another size range of the tables (the thesis's 42 mm piston) takes that range's figures.
study: default
doc: machining tolerances on R, Rc, L, g and t, MRF-132DG batch spread, sprung mass +/-10 %, coil heating
plan:
  method: latin-hypercube   # monte-carlo | latin-hypercube | sobol (Sobol' indices; --plan sobol --samples 704)
  samples: 400              # 400 passing samples put the 95 % Wilson lower bound above 0.99
  seed: 20240613
  batch: 8                  # samples per Dask task (a sample's results do not depend on its batch)
inputs:
  # --- machining (ISO 286 for the fit that makes the valve gap, ISO 2768-1 class m elsewhere) ---
  MRDamper.Geometry.Piston.radius:
    distribution: normal
    # piston diameter 58.7 mm turned to f7: IT7 (50-80 mm) = 30 um wide -> +/-15 um on the
    # diameter, +/-7.5 um on the radius
    tolerance: 7.5 um
    source: "ISO 286-1:2010 Table 1, IT7 for 50-80 mm = 30 um (piston f7)"
  MRDamper.Geometry.Gap.thickness:
    distribution: normal
    # g = (bore - piston)/2: bore honed to H8, IT8 (50-80 mm) = 46 um (sigma 7.67 um), piston f7
    # (sigma 5 um): sigma_g = sqrt(7.67^2 + 5^2)/2 = 4.58 um, +/-3 sigma = 13.7 um
    tolerance: 13.7 um
    source: "ISO 286-1:2010 Table 1, IT8 = 46 um, IT7 = 30 um for 50-80 mm (H8 honed tube, f7 piston)"
  MRDamper.Geometry.Piston.core_radius:
    distribution: normal
    # core diameter 49.8 mm, ISO 2768-m 30-120 mm: +/-0.3 mm on the diameter, +/-0.15 mm on Rc
    tolerance: 0.15 mm
    source: "ISO 2768-1:1989 class m, linear 30-120 mm: +/-0.3 mm (core diameter)"
  MRDamper.Geometry.Piston.pole_length:
    distribution: normal
    tolerance: 0.2 mm
    source: "ISO 2768-1:1989 class m, linear 6-30 mm: +/-0.2 mm (pole length)"
  MRDamper.Geometry.Cylinder.thickness:
    distribution: normal
    tolerance: 0.2 mm
    source: "ISO 2768-1:1989 class m, linear 6-30 mm: +/-0.2 mm (cylinder wall)"
  # --- MR fluid: batch-to-batch spread of LORD MRF-132DG (the datasheet's limits truncate) ---
  MRDamper.Fluid.viscosity:
    distribution: truncated-normal
    # 0.112 +/- 0.02 Pa s is +/-17.9 %; applied to the calibrated effective viscosity
    relative_tolerance: 17.9 %
    within: 3
    source: "LORD MRF-132DG product bulletin DS7015: viscosity 0.112 +/- 0.02 Pa s at 40 C"
  MRDamper.Fluid.yield_scale:
    distribution: truncated-normal
    # density 2.95-3.15 g/cm^3 with iron 7.87 and oil 0.85 g/cm^3 is a particle volume fraction
    # 0.313 +/- 4.5 %; Carlson's tau_y ~ phi^1.5239 turns that into +/-6.9 % of the yield stress
    relative_tolerance: 6.9 %
    within: 3
    source: "LORD DS7015 density 2.95-3.15 g/cm^3; Carlson, LORD 'Designing with MR fluids' (1999): tau_y ~ phi^1.5239"
  # --- vehicle ---
  QuarterCar.SprungMass.mass:
    distribution: uniform
    relative_half_width: 10 %
    source: "issue 13: sprung mass +/-10 % (occupants and luggage)"
  # --- coil temperature: a warmer copper coil takes less current from a voltage-limited driver ---
  MRDamper.Electromagnet.Coil.max_current:
    distribution: coil-heating
    # I = 2 A / (1 + 0.00393 dT): the driver is sized for 2 A at 20 C (no voltage headroom, an
    # assumption), the coil runs from 20 C to 80 C damper-oil temperature (judgement; MRF-132DG
    # is rated -40 to 130 C). dT = 0 K for a current-regulated driver with headroom.
    temperature_rise: [0 K, 60 K]
    coefficient: 0.393 %/K
    source: "IEC 60028:1925 annealed copper, alpha20 = 0.00393 1/K; coil 20-80 C (judgement)"
correlations:
  - inputs: [MRDamper.Geometry.Piston.radius, MRDamper.Geometry.Gap.thickness]
    # both contain the piston diameter: cov(Dp/2, (Db - Dp)/2) = -sigma_Dp^2/4, so
    # rho = -(sigma_Dp/2)/sigma_g = -2.5/4.58
    rho: -0.55
    source: "derived from the f7 piston and H8 bore tolerances above"
  - inputs: [MRDamper.Fluid.viscosity, MRDamper.Fluid.yield_scale]
    # the particle fraction moves both: d ln(eta)/d phi = 2.5/(1 - phi/0.64) = 4.9 (Krieger-Dougherty),
    # sigma_phi = 0.0047 gives 2.3 % of the 5.95 % viscosity spread, so rho = 0.023/0.0595
    rho: 0.39
    source: "Krieger and Dougherty, Trans. Soc. Rheol. 3 (1959) 137, with the DS7015 density range"
hold:
  # the PID is tuned once, on the nominal car and the nominal damper's on-state force; every
  # damper built and every load then runs those gains (the closed-loop cases still see the
  # sampled car and damper). Redesigning it per sample would study another question, at 3x the cost.
  - PAR-PID-DESIGN
  # the band-limited skyhook's corner likewise: set once for the nominal car, whatever the load
  - PAR-SKYHOOK-BAND
targets:
  # the design's own requirements: force window, flux densities, envelope, package, coil
  REQ-DMP-001: 0.99
  REQ-DMP-002: 0.99
  REQ-CMP-002: 0.99
  REQ-CMP-003: 0.99
  REQ-CMP-004: 0.99
  REQ-CMP-005: 0.99
  REQ-CMP-006: 0.99
