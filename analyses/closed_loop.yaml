# Closed-loop cases (thesis chapters 5-6). pid: the thesis's ideal force actuator on the Bouc-Wen
# quarter car (Table 2.4 damper). skyhook-lowpass: the realizable controller, clipped continuous
# skyhook on the body velocity low-passed at the transmissibility crossover sqrt(2) f_body
# (PAR-SKYHOOK-BAND), through the inverse model of the damper designed in chapter 4 (its force law from the design,
# PAR-DESIGNED-DAMPER; current 0-2 A, dissipative forces only, 5 ms lag), judged against the same
# suspension left uncontrolled at 0 A (SemiActiveBenefit). The designed PID gains, the designed
# damper's force law and its on-state force are bound by the constraint blocks' defaults.
defaults:
  type: ClosedLoopResponse
  constants: {duration: 10 s, dt: 1 ms}
analyses:
  - id: AN-PID-STEP
    name: ideal PID on the 75 mm step
    type: ClosedLoopStepResponse
    constants: {controller: pid}
    verifies: [REQ-SYS-013, REQ-SYS-019]
  - id: AN-SKY-STEP
    name: band-limited skyhook through the designed damper against the uncontrolled suspension on the 75 mm step
    type: SemiActiveBenefit
    constants: {controller: skyhook-lowpass}
    bindings: {road: Road.Step}
    verifies: [REQ-CMP-010, REQ-CMP-030]
  - id: AN-PID-SINE
    name: ideal PID on the 75 mm, 20.8 rad/s sine
    constants: {controller: pid}
    bindings: {road: Road.Sine}
    verifies: [REQ-SYS-014]
  - id: AN-SKY-SINE
    name: band-limited skyhook through the designed damper against the uncontrolled suspension on the 75 mm, 20.8 rad/s sine
    type: SemiActiveBenefit
    constants: {controller: skyhook-lowpass}
    bindings: {road: Road.Sine}
    verifies: [REQ-CMP-011, REQ-CMP-031]
  - id: AN-PID-WHITE
    name: ideal PID on the white-noise road
    constants: {controller: pid}
    bindings: {road: Road.WhiteNoise}
    verifies: [REQ-SYS-015]
  - id: AN-SKY-WHITE
    name: band-limited skyhook through the designed damper against the uncontrolled suspension on the white-noise road
    type: SemiActiveBenefit
    constants: {controller: skyhook-lowpass}
    bindings: {road: Road.WhiteNoise}
    verifies: [REQ-CMP-012, REQ-CMP-032]
  - id: AN-PID-UNIFORM
    name: ideal PID on the uniform random road
    constants: {controller: pid}
    bindings: {road: Road.Uniform}
    verifies: [REQ-SYS-016]
  - id: AN-SKY-UNIFORM
    name: band-limited skyhook through the designed damper against the uncontrolled suspension on the uniform random road
    type: SemiActiveBenefit
    constants: {controller: skyhook-lowpass}
    bindings: {road: Road.Uniform}
    verifies: [REQ-CMP-013, REQ-CMP-033]
  - id: AN-PID-MIXED
    name: ideal PID on the mixed sine and uniform road
    constants: {controller: pid}
    bindings: {road: Road.Mixed}
    verifies: [REQ-SYS-017]
  - id: AN-SKY-MIXED
    name: band-limited skyhook through the designed damper against the uncontrolled suspension on the mixed sine and uniform road
    type: SemiActiveBenefit
    constants: {controller: skyhook-lowpass}
    bindings: {road: Road.Mixed}
    verifies: [REQ-CMP-014, REQ-CMP-034]
  - id: AN-PID-ISO
    name: ideal PID on the ISO 8608 class C road
    constants: {controller: pid}
    bindings: {road: Road.Iso8608}
    verifies: [REQ-SYS-018]
  - id: AN-SKY-ISO
    name: band-limited skyhook through the designed damper against the uncontrolled suspension on the ISO 8608 class C road
    type: SemiActiveBenefit
    constants: {controller: skyhook-lowpass}
    bindings: {road: Road.Iso8608}
    verifies: [REQ-CMP-015, REQ-CMP-035]
