# Scenario family (format: shipstudy/evaluation/families.py). Local frame: metres, x east, y north;
# headings in degrees clockwise from north; speeds in m/s.
family: multi-ship
description: >-
  Three encounters one after the other on the way to a destination 7 km ahead: a ship
  crossing from starboard (crossing point at about 300 s), a ship on a reciprocal course
  (meeting at about 490 s) and a ship crossing from port (crossing point at about 630 s).
thesis: "added by this study: three encounters in turn"
expect: [head-on, crossing-give-way, crossing-stand-on]
stages: {head-on: [0], crossing from starboard: [1], crossing from port: [2]}
base:
  agent: {position: [0, 0], heading: 0, speed: 9.26, destination: [0, 7000]}
  vessels:
    - {name: reciprocal course, position: [0, 7500], heading: 180, speed: 6.0}
    - {name: crossing from starboard, position: [1814, 2800], heading: 270, speed: 6.0}
    - {name: crossing from port, position: [-3130, 5800], heading: 90, speed: 5.0}
  max_steps: 2000
variants:
  - {ships: [0], lateral: [-150, 150]}
  - {ships: [1], turn: [-20, 20], pivot_s: 302}
  - {ships: [1], advance: [-200, 200]}
  - {ships: [2], turn: [-20, 20], pivot_s: 626}
  - {ships: [2], advance: [-300, 300]}
  - {ships: [agent], turn: [-2, 2]}
  - {rotate: [0, 360]}
require: {dcpa_below: 400}
