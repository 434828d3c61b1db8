document: component
level: component
requirements:
  - id: REQ-CMP-001
    name: Gap flux density present
    text: At 2 A the flux density in the MR fluid gap shall be positive (the fluid is activated), with the steel and the fluid on their B-H curves.
    source: thesis (4.25) and (4.34), 0 < B
    derived_from: [REQ-DMP-002]
    satisfied_by: [MRDamper.Geometry.Gap]
    verified_by: [PAR-FORCE-SAT-ON]
    criterion: "PAR-FORCE-SAT-ON.gap_flux_density > 0 T"
  - id: REQ-CMP-002
    name: Gap flux density limit
    text: At 2 A the flux density in the MR fluid gap shall not exceed Bmax = 1.5 T, with the steel and the fluid on their B-H curves.
    source: thesis (4.34), B < Bmax; the thesis's linear circuit gives 1.3039 T for its design
    derived_from: [REQ-DMP-002]
    satisfied_by: [MRDamper.Geometry.Gap]
    verified_by: [PAR-FORCE-SAT-ON]
    criterion: "PAR-FORCE-SAT-ON.gap_flux_density <= 1.5 T"
  - id: REQ-CMP-003
    name: Steel not saturated
    text: At 2 A no steel link of the magnetic circuit shall carry more than 1.5 T (the knee of low-carbon steel).
    source: thesis (4.11)-(4.25) evaluated in every link, with the B-H curves; THESIS-NOTES
    rationale: the thesis checks only the gap; its core (link 8, pi Rc^2) would need about 10 T in the linear circuit
    derived_from: [REQ-DMP-002]
    satisfied_by: [MRDamper.Electromagnet.Core]
    verified_by: [PAR-FORCE-SAT-ON]
    criterion: "PAR-FORCE-SAT-ON.steel_max <= 1.5 T"
  - id: REQ-CMP-004
    name: Geometry within the design envelope
    text: Piston radius, core radius, pole length, gap and cylinder thickness shall each lie within the design envelope (R 15-32, Rc 6-28, L 10-25, g 0.8-2.0, t 5-15 mm).
    source: thesis Tables 4.1/4.2 search box, widened as argued in docs/reproduction-design.md (no design in the thesis box meets REQ-DMP-002 and REQ-CMP-003)
    rationale: the envelope is the model's ten values MRDamper.Geometry.<variable>_min and _max, which the optimizer searches in too; the numbers in the text are theirs (a test holds them equal), and a variant that moves them moves this requirement, so it must say why in its source
    derived_from: [REQ-DMP-001, REQ-DMP-002]
    satisfied_by: [MRDamper.Geometry]
    verified_by: [PAR-ENVELOPE]
    criterion: "PAR-ENVELOPE.min_margin >= 0 mm"
  - id: REQ-CMP-005
    name: Outer diameter
    text: The damper body (2 (R + g + t)) shall fit an 80 mm outer diameter.
    source: this project's package assumption for a passenger-car or SUV monotube (docs/reproduction-design.md)
    derived_from: [REQ-DMP-002]
    satisfied_by: [MRDamper.Geometry.Cylinder]
    verified_by: [PAR-ENVELOPE]
    criterion: "PAR-ENVELOPE.outer_diameter <= 80 mm"
  - id: REQ-CMP-006
    name: Coil current density
    text: At 2 A the current density in the coil copper (fill factor 0.6) shall not exceed 12 A/mm^2.
    source: this project's thermal assumption for a potted, oil-cooled coil (docs/reproduction-design.md)
    derived_from: [REQ-DMP-005]
    satisfied_by: [MRDamper.Electromagnet.Coil]
    verified_by: [PAR-ENVELOPE]
    criterion: "PAR-ENVELOPE.coil_current_density <= 12 A/mm^2"
  - id: REQ-CMP-010
    name: Realizable ride comfort, step
    text: On the 75 mm step the realizable semi-active controller (clipped continuous skyhook on the body velocity low-passed at sqrt(2) f_body, through the inverse model of the designed damper, 0-2 A, dissipative only) shall lower the ISO 2631-1 Wk-weighted RMS body acceleration by at least 5 % against the same suspension left uncontrolled (0 A).
    source: ISO 2631-1:1997 (Wk weighting); Karnopp, Crosby & Harwood (1974), Vibration control using semi-active force generators, J. Eng. Ind. 96(2) 619-626; amount stated here as half the 10 % of REQ-SYS-013
    rationale: The 75 mm step excites mainly the body resonance (AN-SKY-STEP.resonance_share above 0.5; most of the uncontrolled weighted body acceleration lies below sqrt(2) f_body), the band where a dissipative force can calm the body; the amount is half the 10 % the ideal PID must reach (REQ-SYS-013), an active force actuator
    derived_from: [REQ-SYS-013]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-STEP]
    criterion: "AN-SKY-STEP.comfort_gain_pct >= 5 percent"
  - id: REQ-CMP-011
    name: Realizable ride comfort, sine
    text: On the 75 mm, 20.8 rad/s sine road the realizable semi-active controller (clipped continuous skyhook on the body velocity low-passed at sqrt(2) f_body, through the inverse model of the designed damper, 0-2 A, dissipative only) shall not raise the ISO 2631-1 Wk-weighted RMS body acceleration by more than 5 % against the same suspension left uncontrolled (0 A); comfort gain at least -5 %.
    source: ISO 2631-1:1997 (Wk weighting); Karnopp, Crosby & Harwood (1974), J. Eng. Ind. 96(2) 619-626 (skyhook; transmissibility above sqrt(2) f_n); thesis 4.3 (5 % tolerance)
    rationale: The 75 mm, 20.8 rad/s sine road excites the body mostly above sqrt(2) f_body (AN-SKY-SINE.resonance_share below 0.5), where every damping force transmits more road motion than the softest setting (the transmissibility curves of all damping ratios cross at sqrt(2) f_n) and the clipped law must stay soft whenever the ideal skyhook force would inject energy; there is little for a dissipative controller to gain, so the requirement bounds the loss by the 5 % design tolerance of thesis 4.3 instead of asking for a gain
    derived_from: [REQ-SYS-014]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-SINE]
    criterion: "AN-SKY-SINE.comfort_gain_pct >= -5 percent"
  - id: REQ-CMP-012
    name: Realizable ride comfort, white-noise
    text: On the white-noise road the realizable semi-active controller (clipped continuous skyhook on the body velocity low-passed at sqrt(2) f_body, through the inverse model of the designed damper, 0-2 A, dissipative only) shall not raise the ISO 2631-1 Wk-weighted RMS body acceleration by more than 5 % against the same suspension left uncontrolled (0 A); comfort gain at least -5 %.
    source: ISO 2631-1:1997 (Wk weighting); Karnopp, Crosby & Harwood (1974), J. Eng. Ind. 96(2) 619-626 (skyhook; transmissibility above sqrt(2) f_n); thesis 4.3 (5 % tolerance)
    rationale: The white-noise road excites the body mostly above sqrt(2) f_body (AN-SKY-WHITE.resonance_share below 0.5), where every damping force transmits more road motion than the softest setting (the transmissibility curves of all damping ratios cross at sqrt(2) f_n) and the clipped law must stay soft whenever the ideal skyhook force would inject energy; there is little for a dissipative controller to gain, so the requirement bounds the loss by the 5 % design tolerance of thesis 4.3 instead of asking for a gain
    derived_from: [REQ-SYS-015]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-WHITE]
    criterion: "AN-SKY-WHITE.comfort_gain_pct >= -5 percent"
  - id: REQ-CMP-013
    name: Realizable ride comfort, uniform
    text: On the uniform random road the realizable semi-active controller (clipped continuous skyhook on the body velocity low-passed at sqrt(2) f_body, through the inverse model of the designed damper, 0-2 A, dissipative only) shall not raise the ISO 2631-1 Wk-weighted RMS body acceleration by more than 5 % against the same suspension left uncontrolled (0 A); comfort gain at least -5 %.
    source: ISO 2631-1:1997 (Wk weighting); Karnopp, Crosby & Harwood (1974), J. Eng. Ind. 96(2) 619-626 (skyhook; transmissibility above sqrt(2) f_n); thesis 4.3 (5 % tolerance)
    rationale: The uniform random road excites the body mostly above sqrt(2) f_body (AN-SKY-UNIFORM.resonance_share below 0.5), where every damping force transmits more road motion than the softest setting (the transmissibility curves of all damping ratios cross at sqrt(2) f_n) and the clipped law must stay soft whenever the ideal skyhook force would inject energy; there is little for a dissipative controller to gain, so the requirement bounds the loss by the 5 % design tolerance of thesis 4.3 instead of asking for a gain
    derived_from: [REQ-SYS-016]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-UNIFORM]
    criterion: "AN-SKY-UNIFORM.comfort_gain_pct >= -5 percent"
  - id: REQ-CMP-014
    name: Realizable ride comfort, mixed
    text: On the mixed sine and uniform road the realizable semi-active controller (clipped continuous skyhook on the body velocity low-passed at sqrt(2) f_body, through the inverse model of the designed damper, 0-2 A, dissipative only) shall not raise the ISO 2631-1 Wk-weighted RMS body acceleration by more than 5 % against the same suspension left uncontrolled (0 A); comfort gain at least -5 %.
    source: ISO 2631-1:1997 (Wk weighting); Karnopp, Crosby & Harwood (1974), J. Eng. Ind. 96(2) 619-626 (skyhook; transmissibility above sqrt(2) f_n); thesis 4.3 (5 % tolerance)
    rationale: The mixed sine and uniform road excites the body mostly above sqrt(2) f_body (AN-SKY-MIXED.resonance_share below 0.5), where every damping force transmits more road motion than the softest setting (the transmissibility curves of all damping ratios cross at sqrt(2) f_n) and the clipped law must stay soft whenever the ideal skyhook force would inject energy; there is little for a dissipative controller to gain, so the requirement bounds the loss by the 5 % design tolerance of thesis 4.3 instead of asking for a gain
    derived_from: [REQ-SYS-017]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-MIXED]
    criterion: "AN-SKY-MIXED.comfort_gain_pct >= -5 percent"
  - id: REQ-CMP-015
    name: Realizable ride comfort, ISO 8608 C
    text: On the ISO 8608 class C road the realizable semi-active controller (clipped continuous skyhook on the body velocity low-passed at sqrt(2) f_body, through the inverse model of the designed damper, 0-2 A, dissipative only) shall lower the ISO 2631-1 Wk-weighted RMS body acceleration by at least 5 % against the same suspension left uncontrolled (0 A).
    source: ISO 2631-1:1997 (Wk weighting); Karnopp, Crosby & Harwood (1974), Vibration control using semi-active force generators, J. Eng. Ind. 96(2) 619-626; amount stated here as half the 10 % of REQ-SYS-018
    rationale: The ISO 8608 class C road excites mainly the body resonance (AN-SKY-ISO.resonance_share above 0.5; most of the uncontrolled weighted body acceleration lies below sqrt(2) f_body), the band where a dissipative force can calm the body; the amount is half the 10 % the ideal PID must reach (REQ-SYS-018), an active force actuator
    derived_from: [REQ-SYS-018]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-ISO]
    criterion: "AN-SKY-ISO.comfort_gain_pct >= 5 percent"
  - id: REQ-CMP-030
    name: Realizable road holding, step
    text: On the 75 mm step the realizable semi-active controller shall not raise the RMS dynamic tire load by more than 5 % against the same suspension left uncontrolled (0 A); road holding gain at least -5 %.
    source: road holding as RMS dynamic tire load kt (zu - r), the usual semi-active trade-off measure; thesis 4.3 (5 % tolerance)
    rationale: a comfort gain bought with a loss of road holding is not an improvement of the suspension; the skyhook law acts on the body's motion only, so the tire load may move either way, and a change within the 5 % design tolerance of thesis 4.3 is not judged a loss
    derived_from: [REQ-SYS-013]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-STEP]
    criterion: "AN-SKY-STEP.road_holding_gain_pct >= -5 percent"
  - id: REQ-CMP-031
    name: Realizable road holding, sine
    text: On the 75 mm, 20.8 rad/s sine road the realizable semi-active controller shall not raise the RMS dynamic tire load by more than 5 % against the same suspension left uncontrolled (0 A); road holding gain at least -5 %.
    source: road holding as RMS dynamic tire load kt (zu - r), the usual semi-active trade-off measure; thesis 4.3 (5 % tolerance)
    rationale: a comfort gain bought with a loss of road holding is not an improvement of the suspension; the skyhook law acts on the body's motion only, so the tire load may move either way, and a change within the 5 % design tolerance of thesis 4.3 is not judged a loss
    derived_from: [REQ-SYS-014]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-SINE]
    criterion: "AN-SKY-SINE.road_holding_gain_pct >= -5 percent"
  - id: REQ-CMP-032
    name: Realizable road holding, white-noise
    text: On the white-noise road the realizable semi-active controller shall not raise the RMS dynamic tire load by more than 5 % against the same suspension left uncontrolled (0 A); road holding gain at least -5 %.
    source: road holding as RMS dynamic tire load kt (zu - r), the usual semi-active trade-off measure; thesis 4.3 (5 % tolerance)
    rationale: a comfort gain bought with a loss of road holding is not an improvement of the suspension; the skyhook law acts on the body's motion only, so the tire load may move either way, and a change within the 5 % design tolerance of thesis 4.3 is not judged a loss
    derived_from: [REQ-SYS-015]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-WHITE]
    criterion: "AN-SKY-WHITE.road_holding_gain_pct >= -5 percent"
  - id: REQ-CMP-033
    name: Realizable road holding, uniform
    text: On the uniform random road the realizable semi-active controller shall not raise the RMS dynamic tire load by more than 5 % against the same suspension left uncontrolled (0 A); road holding gain at least -5 %.
    source: road holding as RMS dynamic tire load kt (zu - r), the usual semi-active trade-off measure; thesis 4.3 (5 % tolerance)
    rationale: a comfort gain bought with a loss of road holding is not an improvement of the suspension; the skyhook law acts on the body's motion only, so the tire load may move either way, and a change within the 5 % design tolerance of thesis 4.3 is not judged a loss
    derived_from: [REQ-SYS-016]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-UNIFORM]
    criterion: "AN-SKY-UNIFORM.road_holding_gain_pct >= -5 percent"
  - id: REQ-CMP-034
    name: Realizable road holding, mixed
    text: On the mixed sine and uniform road the realizable semi-active controller shall not raise the RMS dynamic tire load by more than 5 % against the same suspension left uncontrolled (0 A); road holding gain at least -5 %.
    source: road holding as RMS dynamic tire load kt (zu - r), the usual semi-active trade-off measure; thesis 4.3 (5 % tolerance)
    rationale: a comfort gain bought with a loss of road holding is not an improvement of the suspension; the skyhook law acts on the body's motion only, so the tire load may move either way, and a change within the 5 % design tolerance of thesis 4.3 is not judged a loss
    derived_from: [REQ-SYS-017]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-MIXED]
    criterion: "AN-SKY-MIXED.road_holding_gain_pct >= -5 percent"
  - id: REQ-CMP-035
    name: Realizable road holding, ISO 8608 C
    text: On the ISO 8608 class C road the realizable semi-active controller shall not raise the RMS dynamic tire load by more than 5 % against the same suspension left uncontrolled (0 A); road holding gain at least -5 %.
    source: road holding as RMS dynamic tire load kt (zu - r), the usual semi-active trade-off measure; thesis 4.3 (5 % tolerance)
    rationale: a comfort gain bought with a loss of road holding is not an improvement of the suspension; the skyhook law acts on the body's motion only, so the tire load may move either way, and a change within the 5 % design tolerance of thesis 4.3 is not judged a loss
    derived_from: [REQ-SYS-018]
    satisfied_by: [Controller]
    verified_by: [AN-SKY-ISO]
    criterion: "AN-SKY-ISO.road_holding_gain_pct >= -5 percent"
