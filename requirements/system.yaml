document: system
level: system
requirements:
  - id: REQ-SYS-001
    name: Ride frequency
    text: The quarter car's ride frequency shall lie within 0.7-1.6 Hz, between off-road and smooth-road practice.
    source: thesis 4.3, (4.2)
    derived_from: [REQ-STK-001]
    satisfied_by: [QuarterCar.Spring]
    verified_by: [PAR-RIDE-FREQUENCY]
    criterion: "PAR-RIDE-FREQUENCY.frequency in [0.7, 1.6] Hz"
  - id: REQ-SYS-002
    name: Spring force
    text: The maximum spring force at full deflection shall lie within 3000-4500 N.
    source: thesis 4.3, (4.4)-(4.5); thesis value 3306 N
    rationale: the thesis prints neither the corner mass nor the motion ratio; the model's Ms MR^2 = 508.8 kg is back-solved from the printed 3306 N, so this verdict checks the sizing chain (4.2)-(4.5) and its units, not an independent measurement
    derived_from: [REQ-STK-001]
    satisfied_by: [QuarterCar.Spring]
    verified_by: [PAR-SPRING-FORCE]
    criterion: "PAR-SPRING-FORCE.force in [3000, 4500] N"
  - id: REQ-SYS-003
    name: Off-state damping ratio realised
    text: At 0 A and the 0.5 m/s design velocity the damper shall give the design corner a damping ratio of at least the minimum 0.25 and at most the maximum 0.65, so that the controllable range starts inside the underdamped band.
    source: thesis 4.3, (4.6) (zeta_min 0.25, zeta_max 0.65)
    rationale: the ratio is the damper's equivalent damping F_off / v over the corner's critical damping 2 sqrt(K_s M_s) (K_s from (4.3)); (4.6) sizes the force as zeta F_max, and the report shows that reading (F_off / F_max) beside it
    derived_from: [REQ-STK-001]
    satisfied_by: [MRDamper, QuarterCar]
    verified_by: [PAR-REALISED-DAMPING]
    criterion: "PAR-REALISED-DAMPING.ratio_off in [0.25, 0.65]"
  - id: REQ-SYS-004
    name: On-state damping ratio realised
    text: At 2 A and the 0.5 m/s design velocity the damper shall give the design corner a damping ratio of at least the maximum 0.65 and below 1 (underdamped, no jerk to the passenger).
    source: thesis 4.3, (4.7) (zeta_max 0.65; "required to be underdamped")
    rationale: equivalent damping F_on / v (the B-H on-state force) over the critical damping 2 sqrt(K_s M_s) of the design corner
    derived_from: [REQ-STK-001]
    satisfied_by: [MRDamper, QuarterCar]
    verified_by: [PAR-REALISED-DAMPING]
    criterion: "PAR-REALISED-DAMPING.ratio_on in [0.65, 1.0]"
  - id: REQ-SYS-010
    name: Overshoot below passive
    text: On the 75 mm step the uncontrolled Bouc-Wen MR suspension shall overshoot at least 25 % less than the passive suspension.
    source: thesis 3.2.1 and Table 8.1 (26.16 %)
    rationale: the passive baseline is almost undamped (zeta about 0.02), so large gains over it are expected
    derived_from: [REQ-STK-001]
    satisfied_by: [MRDamper]
    verified_by: [AN-GAIN-OVERSHOOT-BW]
    criterion: "AN-GAIN-OVERSHOOT-BW.improvement_pct >= 25 percent"
  - id: REQ-SYS-011
    name: Settling below passive
    text: On the 75 mm step the uncontrolled Bouc-Wen MR suspension shall settle (2 % band) faster than the passive suspension.
    source: thesis 3.2.1 and Table 8.1 (88.31 %)
    derived_from: [REQ-STK-001]
    satisfied_by: [MRDamper]
    verified_by: [AN-GAIN-SETTLING-BW]
    criterion: "AN-GAIN-SETTLING-BW.improvement_pct > 0 percent"
  - id: REQ-SYS-012
    name: Acceleration not above passive
    text: On the ISO 8608 class C road the ISO 2631-1 weighted RMS sprung-mass acceleration with the MR damper shall not exceed that of the passive suspension.
    source: thesis Table 8.1 (sprung mass acceleration, 8.22 %) and 3.2.6
    derived_from: [REQ-STK-001]
    satisfied_by: [MRDamper, QuarterCar.SprungMass]
    verified_by: [AN-GAIN-ACCEL-BW]
    criterion: "AN-GAIN-ACCEL-BW.improvement_pct >= 0 percent"
  - id: REQ-SYS-013
    name: Controlled overshoot, step
    text: On the 75 mm step the PID-controlled suspension shall reduce the overshoot of the uncontrolled Bouc-Wen suspension by at least 10 %.
    source: thesis 6 and Table 8.4 (55.27 %)
    rationale: the thesis reports 17.89-81.96 % without a target; 10 % is the floor of a material improvement. Off the step, overshoot is read as the peak body displacement over the peak road displacement
    derived_from: [REQ-STK-001]
    satisfied_by: [Controller]
    verified_by: [AN-GAIN-PID-STEP]
    criterion: "AN-GAIN-PID-STEP.improvement_pct >= 10 percent"
  - id: REQ-SYS-014
    name: Controlled overshoot, sine
    text: On the 75 mm, 20.8 rad/s sine road the PID-controlled suspension shall reduce the overshoot of the uncontrolled Bouc-Wen suspension by at least 10 %.
    source: thesis 6 and Table 8.4 (81.96 %)
    rationale: the thesis reports 17.89-81.96 % without a target; 10 % is the floor of a material improvement. Off the step, overshoot is read as the peak body displacement over the peak road displacement
    derived_from: [REQ-STK-001]
    satisfied_by: [Controller]
    verified_by: [AN-GAIN-PID-SINE]
    criterion: "AN-GAIN-PID-SINE.improvement_pct >= 10 percent"
  - id: REQ-SYS-015
    name: Controlled overshoot, white-noise
    text: On the white-noise road the PID-controlled suspension shall reduce the overshoot of the uncontrolled Bouc-Wen suspension by at least 10 %.
    source: thesis 6 and Table 8.4 (56.47 %)
    rationale: the thesis reports 17.89-81.96 % without a target; 10 % is the floor of a material improvement. Off the step, overshoot is read as the peak body displacement over the peak road displacement
    derived_from: [REQ-STK-001]
    satisfied_by: [Controller]
    verified_by: [AN-GAIN-PID-WHITE]
    criterion: "AN-GAIN-PID-WHITE.improvement_pct >= 10 percent"
  - id: REQ-SYS-016
    name: Controlled overshoot, uniform
    text: On the uniform random road the PID-controlled suspension shall reduce the overshoot of the uncontrolled Bouc-Wen suspension by at least 10 %.
    source: thesis 6 and Table 8.4 (61.6 %)
    rationale: the thesis reports 17.89-81.96 % without a target; 10 % is the floor of a material improvement. Off the step, overshoot is read as the peak body displacement over the peak road displacement
    derived_from: [REQ-STK-001]
    satisfied_by: [Controller]
    verified_by: [AN-GAIN-PID-UNIFORM]
    criterion: "AN-GAIN-PID-UNIFORM.improvement_pct >= 10 percent"
  - id: REQ-SYS-017
    name: Controlled overshoot, mixed
    text: On the mixed sine and uniform road the PID-controlled suspension shall reduce the overshoot of the uncontrolled Bouc-Wen suspension by at least 10 %.
    source: thesis 6 and Table 8.4 (61.5 %)
    rationale: the thesis reports 17.89-81.96 % without a target; 10 % is the floor of a material improvement. Off the step, overshoot is read as the peak body displacement over the peak road displacement
    derived_from: [REQ-STK-001]
    satisfied_by: [Controller]
    verified_by: [AN-GAIN-PID-MIXED]
    criterion: "AN-GAIN-PID-MIXED.improvement_pct >= 10 percent"
  - id: REQ-SYS-018
    name: Controlled overshoot, iso-c
    text: On the ISO 8608 class C road the PID-controlled suspension shall reduce the overshoot of the uncontrolled Bouc-Wen suspension by at least 10 %.
    source: thesis 6 and Table 8.4 (17.89 %)
    rationale: the thesis reports 17.89-81.96 % without a target; 10 % is the floor of a material improvement. Off the step, overshoot is read as the peak body displacement over the peak road displacement
    derived_from: [REQ-STK-001]
    satisfied_by: [Controller]
    verified_by: [AN-GAIN-PID-ISO]
    criterion: "AN-GAIN-PID-ISO.improvement_pct >= 10 percent"
  - id: REQ-SYS-019
    name: Controlled settling time
    text: On the 75 mm step the PID-controlled suspension shall settle (2 % band) within 5 s.
    source: thesis 6 and 8.1 ("constant settling time of 5 seconds")
    derived_from: [REQ-STK-001]
    satisfied_by: [Controller]
    verified_by: [AN-PID-STEP]
    criterion: "AN-PID-STEP.settling_time <= 5 s"
  - id: REQ-SYS-020
    name: Closed-loop stability
    text: Every closed-loop pole of the PID-controlled linearized suspension, with the damper's response time between the PID and its force, shall lie in the left half plane.
    source: thesis 5.3, (5.13)-(5.15) and figure 5.2; the response time of thesis 2.3 (Controller.lag)
    rationale: the design keeps every pole of its own loop (no lag) at or left of -0.1 1/s, so its poles cannot show an unstable design; the verdict is on the loop the design leaves the lag out of
    derived_from: [REQ-STK-002]
    satisfied_by: [Controller]
    verified_by: [PAR-PID-STABILITY]
    criterion: "PAR-PID-STABILITY.max_real_pole < 0 1/s"
  - id: REQ-SYS-022
    name: Road holding
    text: On the ISO 8608 class C road the dynamic tire deflection shall stay below the static tire deflection, so that the tire never leaves the road.
    source: thesis 3.2.6 (road type C, vehicle handling); static deflection (ms + mu) g / kt
    derived_from: [REQ-STK-002]
    satisfied_by: [QuarterCar.Tire, QuarterCar.UnsprungMass]
    verified_by: [AN-TIRE-CONTACT]
    criterion: "AN-TIRE-CONTACT.margin > 0 mm"
  - id: REQ-SYS-023
    name: Suspension travel
    text: On the 75 mm step the suspension travel shall not exceed the spring's allowed deflection of 4.5 in.
    source: thesis 4.3 (15 in free length, 4.5 in deflection) and 3.1.1
    derived_from: [REQ-STK-002]
    satisfied_by: [MRDamper.MotionModule, QuarterCar.Spring]
    verified_by: [AN-OL-STEP-BW]
    criterion: "AN-OL-STEP-BW.max_travel <= 4.5 in"
