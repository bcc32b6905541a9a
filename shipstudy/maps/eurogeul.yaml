# Written by `python -m shipstudy.sim.charts` (shipstudy/sim/charts.py); do not edit by hand.
name: eurogeul
source: >-
  Chart 'nl_northsea_shipping_areas_2021.geojson' (Dutch North Sea shipping areas 2021), feature 'DW route naar Europoort'
  (the Eurogeul deep-water route into Rotterdam), its eastern polygon of
  172 vertices cut between two cross lines perpendicular to the route
  and simplified by Douglas-Peucker with a tolerance of 10 m. Chart origin: converted from the Dutch government geo-information objects (GIO) of the Omgevingsregeling for the North Sea (versions 2021-07), found in the public repository peetkes/DispatcherPoc; Dutch regulations carry no copyright (Auteurswet art. 11); a close, unverified copy of the official publication: good for a study map, not for navigation.
route:
  # centre of the channel at its west and east cuts [lat, lon]; own ships sail west to east
  west: [51.9759927, 3.2497016]
  east: [52.0264459, 3.8641904]
  length_m: 42572
width_m:  # across the route, every km along it
  min: 1199
  median: 1200
  max: 2990
polygon:  # [lat, lon] WGS84 deg, counter-clockwise
  - [52.0317940, 3.8630755]
  - [51.9813374, 3.2485142]
  - [51.9706481, 3.2508887]
  - [51.9912040, 3.4962580]
  - [51.9809440, 3.5585230]
  - [51.9805750, 3.5619510]
  - [51.9805850, 3.5654300]
  - [51.9809730, 3.5688510]
  - [51.9817270, 3.5721090]
  - [51.9822350, 3.5736440]
  - [51.9834910, 3.5764660]
  - [51.9842300, 3.5777310]
  - [51.9859000, 3.5799200]
  - [51.9868180, 3.5808260]
  - [51.9887850, 3.5822270]
  - [51.9898180, 3.5827110]
  - [51.9919420, 3.5832270]
  - [51.9940890, 3.5831280]
  - [51.9951510, 3.5828480]
  - [51.9972070, 3.5818380]
  - [51.9981850, 3.5811160]
  - [52.0210978, 3.8653051]
