# Scenario family (format: shipstudy/evaluation/families.py): the thesis's Rotterdam run, west to east
# along the Eurogeul (the map shipstudy/maps/eurogeul.yaml, cut from the Dutch shipping-areas
# chart by shipstudy/sim/charts.py). Positions are WGS84 [lat, lon], headings true (the route's
# 82.4 deg in the local frame is 82.2-82.6 deg true along it); each vessel's name says where it
# was placed: s metres along the route from the centre of the map's west cut (bearing 82.4 deg in
# the local frame), and metres to starboard (+, south) or port (-, north) of the centre line.
# The channel is 1200 m wide (600 m either side of the centre line) except where a side basin
# widens it, 17-23 km along; leaving it ends the episode. The own ship sails the channel's
# centreline route (waypoints every 2 km on the line between the map's cut centres, see
# shipstudy/sim/routes.py), the last waypoint her destination.
family: rotterdam
description: >-
  The complete Rotterdam channel run, 40.6 km west to east along the Eurogeul: overtake a
  group of three slower ships (4-5 m/s) keeping to the starboard side, cross a south-to-north
  flow of four ships (6 m/s, 840 m apart) through a gap in it at about 10 km, where the channel
  meets the Maas precautionary area, then pass three stationary ships 26-36 km along.
thesis: "§5.3.2, fig. 5.6: the Rotterdam run"
expect: [overtaking, overtaking, overtaking, crossing-give-way, crossing-give-way,
         crossing-give-way, crossing-give-way, stationary, stationary, stationary]
stages: {overtaking a group: [0, 1, 2], crossing a flow: [3, 4, 5, 6], passing stationary ships: [7, 8, 9]}
episode_fraction: 0.6      # a long run: 30 episodes of the full profile's 50
base:
  frame: latlon
  centre: [52.0, 3.5]   # the study's frame, the school's: headings below are true (grid 82.4 deg along the route)
  channel: {map: eurogeul}
  max_steps: 6000
  agent: {position: [51.976848, 3.259794], heading: 82.21, speed: 9.26, destination: [52.024984, 3.845804],
          route: {map: eurogeul}}
  vessels:
    - {name: "group 1 (s 1900 m, +180 m)", position: [51.976710, 3.277452], heading: 82.22, speed: 4.5}
    - {name: "group 2 (s 2600 m, +30 m)", position: [51.978899, 3.287249], heading: 82.23, speed: 4.5}
    - {name: "group 3 (s 3300 m, +180 m)", position: [51.978415, 3.297639], heading: 82.24, speed: 4.5}
    - {name: "crossing flow 1 (s 10000 m, +4802 m)", position: [51.945364, 3.403280], heading: 352.32, speed: 6.0}
    - {name: "crossing flow 2 (s 10000 m, +5642 m)", position: [51.937883, 3.404916], heading: 352.33, speed: 6.0}
    - {name: "crossing flow 3 (s 10000 m, +6482 m)", position: [51.930402, 3.406552], heading: 352.33, speed: 6.0}
    - {name: "crossing flow 4 (s 10000 m, +7322 m)", position: [51.922920, 3.408187], heading: 352.33, speed: 6.0}
    - {name: "stationary 1 (s 26000 m, -200 m)", position: [52.008969, 3.624440], heading: 82.5, speed: 0.0}
    - {name: "stationary 2 (s 31000 m, +150 m)", position: [52.011712, 3.697303], heading: 82.56, speed: 0.0}
    - {name: "stationary 3 (s 35500 m, -100 m)", position: [52.019178, 3.761825], heading: 82.61, speed: 0.0}
variants:
  - {ships: [0, 1, 2], advance: [-300, 300]}      # the group, together
  - {ships: [0, 1, 2], speed: [4.0, 5.0]}
  - {ships: [0], lateral: [-60, 60]}
  - {ships: [1], lateral: [-60, 60]}
  - {ships: [2], lateral: [-60, 60]}
  - {ships: [3, 4, 5, 6], advance: [-350, 350]}    # the crossing flow early or late, together
  - {ships: [7], lateral: [-100, 100]}
  - {ships: [8], lateral: [-100, 100]}
  - {ships: [9], lateral: [-100, 100]}
  - {ships: [agent], turn: [-2, 2]}
