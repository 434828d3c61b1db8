document: damper
level: subsystem
requirements:
  - id: REQ-DMP-001
    name: Off-state force
    text: With no coil current the damper shall develop at least 959 N at a piston velocity of 0.5 m/s.
    source: thesis 4.3, (4.6) read as c / c_crit (0.25 x 2 sqrt(K_s M_s) x 0.5 m/s = 959.1 N); the thesis prints 0.25 x 3306 N = 826 N (its 726 N is a slip) and Table 4.1
    rationale: the minimum damping of the ride case, derived from REQ-SYS-003 by the physically consistent reading of (4.6); the thesis sizes the force as zeta x F_spring (826 N), which would give the corner only zeta 0.215, and its own design gives 829.1 N (Table 4.1) or 821.9 N (text); docs/reproduction-design.md shows both numbers
    derived_from: [REQ-SYS-003]
    satisfied_by: [MRDamper.Geometry, MRDamper.Geometry.Piston]
    verified_by: [PAR-FORCE-OFF]
    criterion: "PAR-FORCE-OFF.force >= 959 N"
  - id: REQ-DMP-002
    name: On-state force
    text: At the maximum coil current of 2 A the damper shall develop at least 2494 N at 0.5 m/s, with the steel and the fluid on their B-H curves.
    source: thesis 4.3, (4.7) read as c / c_crit (0.65 x 2 sqrt(K_s M_s) x 0.5 m/s = 2493.6 N; the thesis prints 0.65 x 3306 N = 2150 N) and Table 4.2; saturation per THESIS-NOTES (4.25)
    rationale: derived from REQ-SYS-004 by the physically consistent reading of (4.7) (2150 N would give the corner only zeta 0.56); the linear circuit of the thesis ignores steel saturation, and the force it predicts is not reachable when the core saturates
    derived_from: [REQ-SYS-004]
    satisfied_by: [MRDamper.Electromagnet, MRDamper.Fluid]
    verified_by: [PAR-FORCE-SAT-ON]
    criterion: "PAR-FORCE-SAT-ON.force >= 2494 N"
  - id: REQ-DMP-005
    name: Current range
    text: The damper shall reach the required on-state force (2494 N at 0.5 m/s, zeta 0.65 of the design corner) within the commercial coil current range of 0-2 A.
    source: thesis 4.3 and (4.34)
    rationale: the current is found on the B-H force-current curve of the design (bisection), so a weaker circuit, a wider gap or a softer fluid needs more current and fails; +inf when even 20 A do not reach the force
    derived_from: [REQ-SYS-004]
    satisfied_by: [MRDamper.Electromagnet.Coil]
    verified_by: [PAR-CURRENT-FOR-FORCE]
    criterion: "PAR-CURRENT-FOR-FORCE.current <= 2 A"
  - id: REQ-DMP-003
    name: Force capacity
    text: The damper's on-state force shall cover the largest damping force the Bouc-Wen suspension demands on the 75 mm step.
    source: thesis 3.3 and Table 3.1 (Max 2003 N, designed for 2150 N)
    rationale: demand read as Table 3.1's Max (the signed maximum); the minimum at the step's impact (about -15 kN, ct dr/dt throws the wheel up at 3.5 m/s) is outside the 0.5 m/s design velocity, as in the thesis
    derived_from: [REQ-SYS-004]
    satisfied_by: [MRDamper]
    verified_by: [AN-FORCE-CAPACITY]
    criterion: "AN-FORCE-CAPACITY.margin >= 0 N"
  - id: REQ-DMP-004
    name: Analytical and simulated demand agree
    text: The analytical (linearized) and the simulated damping-force demand on the 75 mm step shall agree within 5 %.
    source: thesis Table 8.3 (1955.52 N against 2003 N, 97.63 % agreement)
    derived_from: [REQ-DMP-003]
    satisfied_by: [MRDamper]
    verified_by: [AN-DEMAND-AGREEMENT]
    criterion: "AN-DEMAND-AGREEMENT.difference_pct <= 5 percent"
