# Scenario family (format: shipstudy/evaluation/families.py). Local frame: metres, x east, y north;
# headings in degrees clockwise from north; speeds in m/s.
family: crossing-port
description: >-
  A ship crosses from port at 60-120 deg to own course, both reaching the crossing point about
  324 s from the start; own ship is the stand-on vessel (rule 17). The traffic here never gives
  way, so own ship must act in the end, and must not turn to port for her (rule 17(c)).
thesis: "added by this study: crossing from port"
expect: [crossing-stand-on]
base:
  agent: {position: [0, 0], heading: 0, speed: 9.26, destination: [0, 5000]}
  vessels:
    - {name: crossing ship from port, position: [-1944, 3000], heading: 90, speed: 6.0}
  max_steps: 1400
variants:
  - {ships: [0], turn: [-30, 30], pivot_s: 324}
  - {ships: [0], speed: [5.0, 7.5], pivot_s: 324}
  - {ships: [0], advance: [-250, 250]}
  - {ships: [agent], turn: [-3, 3]}
  - {rotate: [0, 360]}
require: {dcpa_below: 500}
