# Functional failure analysis (FFA) of the drone navigation recommender and the functions
# around it (Hodge, Hawkins & Alexander 2020, Sect. 6.1). Every function is taken with every
# guideword; `paper: true` marks the four rows of the paper's Table 3 (the deviations that can
# lead to collision). The other rows complete the analysis; their judgements are ours.
# Checked by `assure ffa check assure/data/ffa.yaml`.
system: Drone navigation recommender (PPO-LSTM Grid-World navigator) on an anomaly-search drone
guidewords: [not provided, provided when not required, provided incorrectly]

hazards:
  - id: H-COLLISION
    name: Collision
    description: >-
      The drone strikes an obstacle or leaves the permitted area (the Grid-World treats
      leaving the grid as a collision). In a hazardous building this can destroy the drone,
      injure people nearby or disturb the hazard (e.g. ignite gas).
    severity: catastrophic
  - id: H-STRANDED
    name: Drone stranded
    description: >-
      The drone makes no progress (trapped in a cul-de-sac, oscillating, hovering without a
      plan) until its battery runs out, ending in an uncontrolled descent inside the building.
    severity: hazardous
  - id: H-MISREPORT
    name: Anomaly misreported
    description: >-
      The anomaly's location is not reported, reported too early or reported wrongly, so
      responders go to the wrong place or treat a dangerous area as safe.
    severity: hazardous

assumptions:
  - id: A-OBSTACLES-EQUAL
    text: All obstacles are equally dangerous (one collision penalty), paper Sect. 6.2.1.
  - id: A-SINGLE-ANOMALY
    text: There is a single anomaly, or one that dominates all others, paper Sect. 6.2.1.
  - id: A-SENSING
    text: >-
      The obstacle sensors report the four neighbouring cells correctly; the runtime shield's
      guarantee rests on it (sensor faults are assessed separately, REQ-007).
  - id: A-GRID
    text: >-
      The world is a grid of unit cells and the drone moves one cell N, E, S or W per step
      (the Grid-World abstraction of the paper's Sect. 3).

functions:
  - id: F-SENSE-OBSTACLES
    name: Sense obstacles
    allocated_to: platform
    description: Report, for each of the four neighbouring cells, whether it is blocked.
    deviations:
      - id: FFA-SO-1
        guideword: not provided
        deviation: An adjacent obstacle is not reported (the cell reads free).
        effects: >-
          The recommender and the shield both believe the cell is free; a move into it can be
          planned and executed.
        hazard: H-COLLISION
        severity: catastrophic
        causes: [sensor failure or dropout, thin or transparent obstacle, dust or smoke]
        mitigations:
          - the platform's independent collision avoidance system
          - fault-model testing with obstacle-sensor false negatives (sensor-miss)
        requirements: [REQ-007, REQ-011, REQ-018]
      - id: FFA-SO-2
        guideword: provided when not required
        deviation: An obstacle is reported where there is none (phantom obstacle).
        effects: >-
          Free cells look blocked: longer paths, and the map may appear to have no path at all,
          so the drone wanders or stops.
        hazard: H-STRANDED
        severity: hazardous
        causes: [sensor noise, reflections, debris falling past the sensor]
        mitigations: [halt and hand over when no path exists (runtime assurance)]
        requirements: [REQ-004]
      - id: FFA-SO-3
        guideword: provided incorrectly
        deviation: An obstacle is reported in the wrong direction or cell.
        effects: A real obstacle reads free while a free cell reads blocked; a move into the
          real obstacle can be planned.
        hazard: H-COLLISION
        severity: catastrophic
        causes: [sensor mounting or axis error, wrong heading used to rotate readings]
        mitigations: [sensor calibration and heading checks on the platform]
        requirements: [REQ-007, REQ-011]

  - id: F-LOCATE
    name: Locate the drone (GPS)
    allocated_to: platform
    description: Give the drone's cell, from which the offset to the anomaly is computed.
    deviations:
      - id: FFA-LO-1
        guideword: not provided
        deviation: No position fix.
        effects: The offset to the anomaly is unknown; the recommender cannot steer toward it
          and wanders until the battery is low.
        hazard: H-STRANDED
        severity: hazardous
        causes: [GPS denied indoors, receiver failure]
        mitigations: [the platform holds position and lands on loss of fix]
        requirements: [REQ-009, REQ-013]
      - id: FFA-LO-2
        guideword: provided when not required
        deviation: A stale or spoofed fix is presented as current.
        effects: The recommender steers by a wrong offset; long detours or no progress.
        hazard: H-STRANDED
        severity: hazardous
        causes: [stale buffer after dropout, spoofing]
        mitigations: [fix age and consistency checks on the platform]
        requirements: [REQ-009]
      - id: FFA-LO-3
        guideword: provided incorrectly
        deviation: The position is wrong (noise, multipath indoors).
        effects: >-
          The offset to the anomaly is wrong: detours, and the anomaly's location is reported
          wrongly. Obstacle sensing is local, so the shield still prevents collisions.
        hazard: H-MISREPORT
        severity: hazardous
        causes: [multipath, too few satellites, drift]
        mitigations: [fault-model testing with GPS noise (gps-noise)]
        requirements: [REQ-009, REQ-014]

  - id: F-SENSE-ANOMALY
    name: Sense the anomaly direction
    allocated_to: platform
    description: Give the direction of the anomaly (the goal) from the drone.
    deviations:
      - id: FFA-SA-1
        guideword: not provided
        deviation: No anomaly reading.
        effects: No guidance; the drone wanders until the battery is low.
        hazard: H-STRANDED
        severity: hazardous
        causes: [sensor failure, anomaly below detection threshold]
        mitigations: ["stuck monitor: halt and hand over when no progress is made",
                      "fault-model testing with anomaly-reading dropouts (anomaly-dropout)"]
        requirements: [REQ-004, REQ-013, REQ-016]
      - id: FFA-SA-2
        guideword: provided when not required
        deviation: A false anomaly is sensed (e.g. gas accumulated by poor ventilation).
        effects: >-
          The drone flies to a false site. The paper's procedure confirms a site by circling
          before reporting it (Sect. 6.2.1), so the false positive costs time only.
        severity: minor
        causes: [gas accumulation, sensor cross-sensitivity]
        mitigations: [confirmation by circling the site before reporting]
        note: Judged not hazardous because a site is confirmed before it is reported.
      - id: FFA-SA-3
        guideword: provided incorrectly
        deviation: The direction is wrong or switches between sites (see-sawing).
        effects: The drone oscillates between directions and makes no progress.
        hazard: H-STRANDED
        severity: hazardous
        causes: [several anomalies (paper Sect. 6.2.1), gradients distorted by airflow]
        mitigations: [stuck monitor and runtime assurance fallback,
                      "fault-model testing with direction noise and a stuck reading
                       (anomaly-noise, anomaly-stuck)"]
        requirements: [REQ-004, REQ-016]

  - id: F-DETERMINE-MOVE
    name: Determine which way to move
    allocated_to: recommender
    description: The navigation recommender chooses the next move (N, E, S or W) or halts.
    deviations:
      - id: FFA-DM-1
        guideword: not provided
        deviation: No move is recommended (no path exists, or the recommender is stuck).
        effects: The drone hovers without a plan; if nothing takes over, the battery runs out.
        hazard: H-STRANDED
        severity: hazardous
        causes: [unsolvable layout, cul-de-sac, policy loop]
        mitigations: [runtime assurance hands over to a complete planner, then halts]
        requirements: [REQ-003, REQ-004, REQ-017]
      - id: FFA-DM-2
        guideword: provided when not required
        deviation: A move is recommended after the anomaly is reached or after a handover.
        effects: >-
          Commands conflict with the fallback, return home or landing; the drone may leave a
          safe path.
        hazard: H-COLLISION
        severity: catastrophic
        causes: [recommender not disengaged on handover]
        mitigations: [the runtime assurance switch gives the fallback exclusive control]
        requirements: [REQ-001, REQ-004]
      - id: FFA-DM-3
        guideword: provided incorrectly
        deviation: Plans collision.
        effects: Potentially catastrophic.
        hazard: H-COLLISION
        severity: catastrophic
        paper: true
        causes:
          - the learned policy generalises poorly to unseen layouts
          - training cases not representative (too few edge cases)
          - test cases too similar to training cases to reveal it
          - the deployed artifact is not the policy that was tested
        mitigations:
          - runtime shield masks moves into sensed obstacles
          - tests on suites distinct from training, covering the edge cases
          - the deployed artifact flown against the tested policy (equivalence)
        requirements: [REQ-001, REQ-002, REQ-005, REQ-006, REQ-010, REQ-015]
      - id: FFA-DM-4
        guideword: provided incorrectly
        deviation: Plans moves that make no progress (cul-de-sac, oscillation).
        effects: The drone is trapped (paper Sect. 6.2.1) and the battery runs out.
        hazard: H-STRANDED
        severity: hazardous
        causes: [memoryless policy re-visits cells, deep cul-de-sacs]
        mitigations: [LSTM memory, stuck monitor and runtime assurance fallback]
        requirements: [REQ-003, REQ-004, REQ-017]

  - id: F-MOVE
    name: Move
    allocated_to: platform
    description: The flight controller executes the recommended move.
    deviations:
      - id: FFA-MV-1
        guideword: not provided
        deviation: The commanded move is not executed.
        effects: >-
          The drone stays where it is; the next observation shows its true position and the
          recommender plans again.
        severity: minor
        causes: [controller fault, command lost]
        mitigations: [replanning from each new observation]
        note: Judged not hazardous; a repeated failure shows up as no progress (FFA-DM-4).
      - id: FFA-MV-2
        guideword: provided when not required
        deviation: Unplanned move.
        effects: Potentially catastrophic.
        hazard: H-COLLISION
        severity: catastrophic
        paper: true
        causes: [wind gust (paper Sect. 6.2.1), controller fault]
        mitigations: [fault-model testing with wind, platform collision avoidance]
        requirements: [REQ-008, REQ-012]
      - id: FFA-MV-3
        guideword: provided incorrectly
        deviation: Move inconsistent with plan.
        effects: Potentially catastrophic.
        hazard: H-COLLISION
        severity: catastrophic
        paper: true
        causes: [wind drift, heading error, actuator fault]
        mitigations: [fault-model testing with wind, platform collision avoidance]
        requirements: [REQ-008, REQ-012]

  - id: F-AVOID-COLLISION
    name: Avoid collision
    allocated_to: recommender
    description: >-
      Prevent moves into obstacles: in assure, the runtime shield that masks moves into sensed
      obstacles; on the drone, also the platform's own collision avoidance system.
    deviations:
      - id: FFA-AC-1
        guideword: not provided
        deviation: Collision avoidance does not act when a move leads into an obstacle.
        effects: Potentially catastrophic.
        hazard: H-COLLISION
        severity: catastrophic
        paper: true
        causes: [shield disabled or bypassed, avoidance system failure]
        mitigations: [shielded evaluation at scale, independent platform avoidance]
        requirements: [REQ-001, REQ-011]
      - id: FFA-AC-2
        guideword: provided when not required
        deviation: Avoidance intervenes when no obstacle threatens (spurious intervention).
        effects: Safe moves are vetoed; detours, and the drone may stop short of the anomaly.
        hazard: H-STRANDED
        severity: hazardous
        causes: [phantom obstacle readings, over-conservative masking]
        mitigations: [measure interventions and success with the shield on]
        requirements: [REQ-003, REQ-004]
      - id: FFA-AC-3
        guideword: provided incorrectly
        deviation: Avoidance steers into another obstacle or off the area.
        effects: A collision caused by the barrier meant to prevent it.
        hazard: H-COLLISION
        severity: catastrophic
        causes: [fallback move chosen without checking its own cell]
        mitigations: [the shield halts when every move is blocked, never guesses]
        requirements: [REQ-001]

  - id: F-REPORT-ANOMALY
    name: Report the anomaly location
    allocated_to: platform
    description: Tell the operator where the anomaly is once the drone has reached it.
    deviations:
      - id: FFA-RA-1
        guideword: not provided
        deviation: The anomaly is reached but its location is not reported.
        effects: Responders are not told; the area may be presumed safe.
        hazard: H-MISREPORT
        severity: hazardous
        causes: [communications loss, report not triggered]
        mitigations: [store and forward; report on landing]
        requirements: [REQ-014]
      - id: FFA-RA-2
        guideword: provided when not required
        deviation: A location is reported before the anomaly is reached.
        effects: Responders go to a place the drone has not confirmed.
        hazard: H-MISREPORT
        severity: hazardous
        causes: [report triggered on a timeout or a halt]
        mitigations: [report only on arrival, with the arrival cell]
        requirements: [REQ-014]
      - id: FFA-RA-3
        guideword: provided incorrectly
        deviation: The wrong location is reported.
        effects: Responders go to the wrong place.
        hazard: H-MISREPORT
        severity: hazardous
        causes: [position error (FFA-LO-3)]
        mitigations: [report position with its uncertainty]
        requirements: [REQ-009, REQ-014]

  - id: F-RETURN-OR-LAND
    name: Return home or land
    allocated_to: platform
    description: >-
      After a halt or a handover, follow the flight path back to base, or land where the
      return path is no longer safe (paper Sect. 6.2.1).
    deviations:
      - id: FFA-RL-1
        guideword: not provided
        deviation: The drone neither returns nor lands after a halt (trapped in a cul-de-sac).
        effects: The battery runs out and the drone descends uncontrolled.
        hazard: H-STRANDED
        severity: hazardous
        causes: [handover never signalled, return-to-home fault]
        mitigations: [the recommender halts and signals every unsolvable or stuck episode]
        requirements: [REQ-004, REQ-013]
      - id: FFA-RL-2
        guideword: provided when not required
        deviation: Return home or landing is triggered during a search that could succeed.
        effects: The search is abandoned; the anomaly is not found in time.
        hazard: H-MISREPORT
        severity: hazardous
        causes: [over-eager stuck monitor]
        mitigations: [measure success on solvable layouts with runtime assurance on]
        requirements: [REQ-003]
      - id: FFA-RL-3
        guideword: provided incorrectly
        deviation: The return path is no longer safe (collapsed building) or the landing spot
          is unsafe.
        effects: The drone strikes debris on the way back or lands on a hazard.
        hazard: H-COLLISION
        severity: catastrophic
        causes: [environment changed since the outbound flight]
        mitigations: [land and await rescue when the return path is unsafe (paper)]
        requirements: [REQ-013]
