# Scenario family (format: shipstudy/evaluation/families.py). Local frame: metres, x east, y north;
# headings in degrees clockwise from north; speeds in m/s.
family: crossing-starboard
description: >-
  A ship crosses from starboard at 60-120 deg to own course, both reaching the crossing point
  about 324 s from the start; own ship is the give-way vessel and should act early, turning to
  starboard and passing astern of her (COLREGs rules 15, 16).
thesis: "§5.3.1, fig. 5.5 (d): crossing"
expect: [crossing-give-way]
base:
  agent: {position: [0, 0], heading: 0, speed: 9.26, destination: [0, 5000]}
  vessels:
    - {name: crossing ship from starboard, position: [1944, 3000], heading: 270, speed: 6.0}
  max_steps: 1400
variants:
  - {ships: [0], turn: [-30, 30], pivot_s: 324}   # crossing angle 60 ... 120 deg
  - {ships: [0], speed: [5.0, 7.5], pivot_s: 324}
  - {ships: [0], advance: [-250, 250]}             # early or late at the crossing point
  - {ships: [agent], turn: [-3, 3]}
  - {rotate: [0, 360]}
require: {dcpa_below: 500}
