# Open-loop cases (thesis chapter 3): the quarter car with a damper model on a road block.
# Every case drives over a road block of the BDD (Road.Step, Road.Sine, ...: kind and parameters);
# the damper model block (default DamperModel.BoucWenThesis) and the quarter-car values are
# bound by the constraint block's defaults. Step cases run 60 s so
# that the almost undamped passive car settles inside the run.
defaults:
  type: QuarterCarResponse
  constants: {duration: 10 s, dt: 1 ms}
analyses:
  - id: AN-OL-STEP-PASSIVE
    name: passive suspension on the 75 mm step
    type: QuarterCarStepResponse
    constants: {duration: 60 s}
    bindings: {damper: DamperModel.Passive}
    verifies: [REQ-SYS-010, REQ-SYS-011]
  - id: AN-OL-STEP-BW
    name: Bouc-Wen MR damper (u = 0) on the 75 mm step
    type: QuarterCarStepResponse
    constants: {duration: 60 s}
    verifies: [REQ-SYS-010, REQ-SYS-011, REQ-SYS-023, REQ-DMP-003, REQ-DMP-004]
  - id: AN-OL-ISO-PASSIVE
    name: passive suspension on the ISO 8608 class C road
    bindings: {road: Road.Iso8608, damper: DamperModel.Passive}
    verifies: [REQ-SYS-012]
  - id: AN-OL-STEP
    name: uncontrolled Bouc-Wen quarter car on the 75 mm step
    type: QuarterCarStepResponse
    verifies: [REQ-SYS-013]
  - id: AN-OL-SINE
    name: uncontrolled Bouc-Wen quarter car on the 75 mm, 20.8 rad/s sine
    bindings: {road: Road.Sine}
    verifies: [REQ-SYS-014]
  - id: AN-OL-WHITE
    name: uncontrolled Bouc-Wen quarter car on the white-noise road
    bindings: {road: Road.WhiteNoise}
    verifies: [REQ-SYS-015]
  - id: AN-OL-UNIFORM
    name: uncontrolled Bouc-Wen quarter car on the uniform random road
    bindings: {road: Road.Uniform}
    verifies: [REQ-SYS-016]
  - id: AN-OL-MIXED
    name: uncontrolled Bouc-Wen quarter car on the mixed sine and uniform road
    bindings: {road: Road.Mixed}
    verifies: [REQ-SYS-017]
  - id: AN-OL-ISO
    name: uncontrolled Bouc-Wen quarter car on the ISO 8608 class C road
    bindings: {road: Road.Iso8608}
    verifies: [REQ-SYS-018, REQ-SYS-012, REQ-SYS-022]
