# Scenario family of cases (format: shipstudy/evaluation/families.py): the real encounters of
# data/ais/SolentAIS_20160112_130211.csv, written by shipstudy/evaluation/real_encounters.py as
# `python -m shipstudy ais-encounters data/ais/SolentAIS_20160112_130211.csv --name solent-ais`.
# Data: AIS data from the Stone Soup project demos (dstl/Stone-Soup, MIT licence, Crown Copyright Dstl)
# Do not edit by hand: run the command again.
family: solent-ais
description: 'Real close-quarters situations of SolentAIS_20160112_130211.csv: own ship in the place of one of two
  vessels whose straight-line CPA fell below 926 m within 10 min, every other vessel around replayed from the recording;
  land from the OpenStreetMap coastline'
thesis: 'added by this study: real traffic (AIS)'
cases:
- name: 227273000-meets-232002939-t10
  description: 'MMSI 227273000 meets MMSI 232002939 10 s into the recording (straight-line CPA 306 m in 488 s, 6132
    m apart); own ship stands for MMSI 227273000; 20 vessels replayed; left out: 1 recorded over only part of the
    time, 2 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.749908
    - -1.086714
    heading: 333.77
    speed: 9.311
    destination:
    - 50.784655
    - -1.1057547
  vessels:
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 10
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 10
  - name: MMSI 235011206
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235011206
      start: 10
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 10
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 10
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 10
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 10
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 10
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 10
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 10
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 10
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 10
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 10
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 10
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 10
  - name: MMSI 235089392
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235089392
      start: 10
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 10
  - name: MMSI 236112059
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 236112059
      start: 10
  - name: MMSI 247005000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247005000
      start: 10
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 10
- name: 235011206-meets-227273000-t10
  description: 'MMSI 235011206 meets MMSI 227273000 10 s into the recording (straight-line CPA 124 m in 345 s, 3148
    m apart); own ship stands for MMSI 235011206; 26 vessels replayed; left out: 1 recorded over only part of the
    time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7706052
    - -1.1171459
    heading: 50.86
    speed: 3.052
    destination:
    - 50.7805639
    - -1.1033203
  vessels:
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 10
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 10
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 10
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 10
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 10
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 10
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 10
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 10
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 10
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 10
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 10
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 10
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 10
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 10
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 10
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 10
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 10
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 10
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 10
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 10
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 10
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 10
  - name: MMSI 235089392
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235089392
      start: 10
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 10
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 10
  - name: MMSI 247005000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247005000
      start: 10
- name: 311855000-meets-235070762-t330
  description: 'MMSI 311855000 meets MMSI 235070762 330 s into the recording (straight-line CPA 730 m in 424 s,
    3449 m apart); own ship stands for MMSI 311855000; 10 vessels replayed; left out: 0 recorded over only part
    of the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7389922
    - -1.0743189
    heading: 306.0
    speed: 5.35
    destination:
    - 50.7618466
    - -1.0894328
  vessels:
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 330
  - name: MMSI 235011206
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235011206
      start: 330
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 330
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 330
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 330
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 330
  - name: MMSI 236112059
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 236112059
      start: 330
  - name: MMSI 247006000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247006000
      start: 330
  - name: MMSI 249050000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 249050000
      start: 330
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 330
- name: 235099969-meets-227273000-t700
  description: 'MMSI 235099969 meets MMSI 227273000 700 s into the recording (straight-line CPA 400 m in 593 s,
    2557 m apart); own ship stands for MMSI 235099969; 58 vessels replayed; left out: 3 recorded over only part
    of the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.810901
    - -1.1003374
    heading: 289.39
    speed: 3.087
    destination:
    - 50.8157317
    - -1.1197801
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 700
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 700
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 700
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 700
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 700
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 700
  - name: MMSI 232003387
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232003387
      start: 700
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 700
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 700
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 700
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 700
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 700
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 700
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 700
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 700
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 700
  - name: MMSI 235011206
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235011206
      start: 700
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 700
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 700
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 700
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 700
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 700
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 700
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 700
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 700
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 700
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 700
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 700
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 700
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 700
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 700
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 700
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 700
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 700
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 700
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 700
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 700
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 700
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 700
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 700
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 700
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 700
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 700
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 700
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 700
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 700
  - name: MMSI 235089392
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235089392
      start: 700
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 700
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 700
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 700
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 700
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 700
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 700
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 700
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 700
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 700
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 700
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 700
- name: 311855000-meets-235007473-t880
  description: 'MMSI 311855000 meets MMSI 235007473 880 s into the recording (straight-line CPA 900 m in 509 s,
    5186 m apart); own ship stands for MMSI 311855000; 58 vessels replayed; left out: 3 recorded over only part
    of the time, 2 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7599056
    - -1.0892808
    heading: 0.0
    speed: 4.468
    destination:
    - 50.7795426
    - -1.0988486
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 880
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 880
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 880
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 880
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 880
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 880
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 880
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 880
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 880
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 880
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 880
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 880
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 880
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 880
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 880
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 880
  - name: MMSI 235011206
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235011206
      start: 880
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 880
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 880
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 880
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 880
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 880
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 880
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 880
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 880
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 880
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 880
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 880
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 880
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 880
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 880
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 880
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 880
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 880
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 880
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 880
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 880
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 880
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 880
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 880
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 880
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 880
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 880
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 880
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 880
  - name: MMSI 235089392
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235089392
      start: 880
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 880
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 880
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 880
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 880
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 880
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 880
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 880
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 880
  - name: MMSI 249050000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 249050000
      start: 880
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 880
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 880
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 880
- name: 247005000-meets-247007000-t950
  description: 'MMSI 247005000 meets MMSI 247007000 950 s into the recording (straight-line CPA 923 m in 557 s,
    6836 m apart); own ship stands for MMSI 247005000; 2 vessels replayed; left out: 0 recorded over only part of
    the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7826529
    - -1.2071302
    heading: 298.92
    speed: 5.762
    destination:
    - 50.7980141
    - -1.2500566
  vessels:
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 950
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 950
- name: 247007000-meets-247005000-t950
  description: 'MMSI 247007000 meets MMSI 247005000 950 s into the recording (straight-line CPA 923 m in 557 s,
    6836 m apart); own ship stands for MMSI 247007000; 1 vessels replayed; left out: 0 recorded over only part of
    the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.8138183
    - -1.2906975
    heading: 136.45
    speed: 6.533
    destination:
    - 50.7966284
    - -1.2504947
  vessels:
  - name: MMSI 235008564
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008564
      start: 950
- name: 235070762-meets-235007473-t1050
  description: 'MMSI 235070762 meets MMSI 235007473 1050 s into the recording (straight-line CPA 818 m in 255 s,
    3523 m apart); own ship stands for MMSI 235070762; 57 vessels replayed; left out: 2 recorded over only part
    of the time, 2 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7658957
    - -1.0887907
    heading: 327.5
    speed: 3.072
    destination:
    - 50.7824279
    - -1.1028115
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 1050
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 1050
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 1050
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 1050
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 1050
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 1050
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 1050
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 1050
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 1050
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 1050
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 1050
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 1050
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 1050
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 1050
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 1050
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 1050
  - name: MMSI 235011206
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235011206
      start: 1050
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 1050
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 1050
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 1050
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 1050
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 1050
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 1050
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 1050
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 1050
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 1050
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 1050
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 1050
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 1050
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 1050
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 1050
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 1050
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 1050
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 1050
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 1050
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 1050
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 1050
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 1050
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 1050
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 1050
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 1050
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 1050
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 1050
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 1050
  - name: MMSI 235089392
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235089392
      start: 1050
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 1050
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 1050
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 1050
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 1050
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 1050
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 1050
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 1050
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 1050
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 1050
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 1050
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 1050
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 1050
- name: 235069877-meets-311855000-t1090
  description: 'MMSI 235069877 meets MMSI 311855000 1090 s into the recording (straight-line CPA 860 m in 230 s,
    2766 m apart); own ship stands for MMSI 235069877; 58 vessels replayed; left out: 2 recorded over only part
    of the time, 1 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7892702
    - -1.110133
    heading: 161.0
    speed: 7.254
    destination:
    - 50.7529895
    - -1.1594854
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 1090
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 1090
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 1090
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 1090
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 1090
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 1090
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 1090
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 1090
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 1090
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 1090
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 1090
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 1090
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 1090
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 1090
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 1090
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 1090
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 1090
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 1090
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 1090
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 1090
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 1090
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 1090
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 1090
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 1090
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 1090
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 1090
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 1090
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 1090
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 1090
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 1090
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 1090
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 1090
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 1090
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 1090
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 1090
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 1090
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 1090
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 1090
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 1090
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 1090
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 1090
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 1090
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 1090
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 1090
  - name: MMSI 235089392
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235089392
      start: 1090
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 1090
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 1090
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 1090
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 1090
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 1090
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 1090
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 1090
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 1090
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 1090
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 1090
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 1090
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 1090
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 1090
- name: 235031617-meets-235031618-t1120
  description: 'MMSI 235031617 meets MMSI 235031618 1120 s into the recording (straight-line CPA 196 m in 349 s,
    2637 m apart); own ship stands for MMSI 235031617; 4 vessels replayed; left out: 0 recorded over only part of
    the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.751972
    - -1.1844174
    heading: 234.0
    speed: 4.836
    destination:
    - 50.7351439
    - -1.2122841
  vessels:
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 1120
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 1120
  - name: MMSI 247005000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247005000
      start: 1120
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 1120
- name: 235072757-meets-235007473-t1280
  description: 'MMSI 235072757 meets MMSI 235007473 1280 s into the recording (straight-line CPA 868 m in 61 s,
    1309 m apart); own ship stands for MMSI 235072757; 57 vessels replayed; left out: 0 recorded over only part
    of the time, 2 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.775654
    - -1.0934873
    heading: 307.08
    speed: 3.182
    destination:
    - 50.7891092
    - -1.1097758
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 1280
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 1280
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 1280
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 1280
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 1280
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 1280
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 1280
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 1280
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 1280
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 1280
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 1280
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 1280
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 1280
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 1280
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 1280
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 1280
  - name: MMSI 235011206
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235011206
      start: 1280
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 1280
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 1280
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 1280
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 1280
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 1280
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 1280
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 1280
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 1280
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 1280
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 1280
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 1280
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 1280
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 1280
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 1280
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 1280
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 1280
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 1280
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 1280
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 1280
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 1280
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 1280
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 1280
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 1280
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 1280
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 1280
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 1280
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 1280
  - name: MMSI 235089392
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235089392
      start: 1280
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 1280
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 1280
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 1280
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 1280
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 1280
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 1280
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 1280
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 1280
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 1280
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 1280
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 1280
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 1280
- name: 235007473-meets-235031618-t2020
  description: 'MMSI 235007473 meets MMSI 235031618 2020 s into the recording (straight-line CPA 262 m in 452 s,
    5608 m apart); own ship stands for MMSI 235007473; 57 vessels replayed; left out: 2 recorded over only part
    of the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7823765
    - -1.1032679
    heading: 242.23
    speed: 7.668
    destination:
    - 50.7404966
    - -1.151752
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 2020
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2020
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 2020
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2020
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 2020
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2020
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 2020
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 2020
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2020
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2020
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2020
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2020
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2020
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 2020
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 2020
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2020
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2020
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 2020
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2020
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2020
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2020
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2020
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2020
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 2020
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 2020
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2020
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2020
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 2020
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2020
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2020
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2020
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2020
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2020
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2020
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 2020
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 2020
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2020
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2020
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 2020
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2020
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2020
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2020
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2020
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2020
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 2020
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2020
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2020
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2020
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2020
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2020
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2020
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2020
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 2020
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2020
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 2020
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2020
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2020
- name: 235031618-meets-235007473-t2020
  description: 'MMSI 235031618 meets MMSI 235007473 2020 s into the recording (straight-line CPA 262 m in 452 s,
    5608 m apart); own ship stands for MMSI 235031618; 26 vessels replayed; left out: 1 recorded over only part
    of the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7553289
    - -1.1703467
    heading: 57.0
    speed: 4.733
    destination:
    - 50.768
    - -1.1353414
  vessels:
  - name: MMSI 232005270
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232005270
      start: 2020
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2020
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2020
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2020
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 2020
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2020
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2020
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 2020
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2020
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2020
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2020
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 2020
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2020
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2020
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 2020
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2020
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2020
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2020
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2020
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2020
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2020
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2020
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2020
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2020
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2020
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2020
- name: 247007000-meets-235007473-t2050
  description: 'MMSI 247007000 meets MMSI 235007473 2050 s into the recording (straight-line CPA 693 m in 587 s,
    7742 m apart); own ship stands for MMSI 247007000; 4 vessels replayed; left out: 1 recorded over only part of
    the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7852385
    - -1.2161584
    heading: 117.3
    speed: 5.556
    destination:
    - 50.7707335
    - -1.1740209
  vessels:
  - name: MMSI 232005270
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232005270
      start: 2050
  - name: MMSI 235008564
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008564
      start: 2050
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 2050
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 2050
- name: 235031618-meets-235014661-t2560
  description: 'MMSI 235031618 meets MMSI 235014661 2560 s into the recording (straight-line CPA 468 m in 580 s,
    3219 m apart); own ship stands for MMSI 235031618; 58 vessels replayed; left out: 0 recorded over only part
    of the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7671651
    - -1.1390047
    heading: 61.99
    speed: 4.58
    destination:
    - 50.77798
    - -1.1073734
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 2560
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2560
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 2560
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2560
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 2560
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2560
  - name: MMSI 232005270
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232005270
      start: 2560
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 2560
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 2560
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2560
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2560
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2560
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2560
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2560
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 2560
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 2560
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 2560
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2560
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2560
  - name: MMSI 235014661
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235014661
      start: 2560
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2560
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2560
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2560
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2560
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2560
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 2560
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2560
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2560
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 2560
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2560
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2560
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2560
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2560
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2560
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 2560
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2560
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 2560
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2560
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2560
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 2560
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2560
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 2560
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2560
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2560
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2560
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2560
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2560
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2560
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2560
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2560
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2560
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2560
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2560
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2560
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2560
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 2560
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2560
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2560
- name: 235006680-meets-235008564-t2760
  description: 'MMSI 235006680 meets MMSI 235008564 2760 s into the recording (straight-line CPA 922 m in 61 s,
    1554 m apart); own ship stands for MMSI 235006680; 1 vessels replayed; left out: 0 recorded over only part of
    the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7929228
    - -1.3023969
    heading: 18.61
    speed: 5.71
    destination:
    - 50.822064
    - -1.2999745
  vessels:
  - name: MMSI 235008564
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008564
      start: 2760
- name: 235069877-meets-235082557-t2840
  description: 'MMSI 235069877 meets MMSI 235082557 2840 s into the recording (straight-line CPA 426 m in 498 s,
    3343 m apart); own ship stands for MMSI 235069877; 6 vessels replayed; left out: 1 recorded over only part of
    the time, 1 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.740646
    - -1.1583714
    heading: 57.2
    speed: 7.686
    destination:
    - 50.7822245
    - -1.1032725
  vessels:
  - name: MMSI 232005270
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232005270
      start: 2840
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 2840
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 2840
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 2840
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2840
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2840
- name: 235082557-meets-235069877-t2840
  description: 'MMSI 235082557 meets MMSI 235069877 2840 s into the recording (straight-line CPA 426 m in 498 s,
    3343 m apart); own ship stands for MMSI 235082557; 58 vessels replayed; left out: 1 recorded over only part
    of the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7674599
    - -1.1369762
    heading: 116.45
    speed: 3.036
    destination:
    - 50.7786108
    - -1.1220577
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 2840
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2840
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 2840
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2840
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 2840
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2840
  - name: MMSI 232005270
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232005270
      start: 2840
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 2840
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 2840
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2840
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2840
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2840
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2840
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2840
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 2840
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 2840
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 2840
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2840
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2840
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2840
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2840
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2840
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2840
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2840
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 2840
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 2840
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2840
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2840
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 2840
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2840
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2840
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2840
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2840
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2840
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 2840
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2840
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 2840
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2840
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2840
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 2840
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2840
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2840
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2840
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2840
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2840
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 2840
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2840
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2840
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2840
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2840
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2840
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2840
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2840
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2840
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2840
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 2840
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2840
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2840
- name: 247007000-meets-235069877-t2840
  description: 'MMSI 247007000 meets MMSI 235069877 2840 s into the recording (straight-line CPA 728 m in 377 s,
    2815 m apart); own ship stands for MMSI 247007000; 51 vessels replayed; left out: 1 recorded over only part
    of the time, 0 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7659167
    - -1.1604774
    heading: 120.19
    speed: 5.745
    destination:
    - 50.7539644
    - -1.125913
  vessels:
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2840
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2840
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 2840
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2840
  - name: MMSI 232005270
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232005270
      start: 2840
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 2840
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2840
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2840
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2840
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2840
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2840
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 2840
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 2840
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2840
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2840
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2840
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2840
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2840
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2840
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2840
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 2840
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 2840
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2840
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2840
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 2840
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2840
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2840
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2840
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2840
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2840
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 2840
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2840
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 2840
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2840
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2840
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2840
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 2840
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2840
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2840
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2840
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2840
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2840
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2840
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2840
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2840
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2840
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2840
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2840
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2840
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2840
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2840
- name: 232002939-meets-235031618-t2880
  description: 'MMSI 232002939 meets MMSI 235031618 2880 s into the recording (straight-line CPA 771 m in 334 s,
    2473 m apart); own ship stands for MMSI 232002939; 54 vessels replayed; left out: 2 recorded over only part
    of the time, 3 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7944086
    - -1.1127313
    heading: 174.59
    speed: 3.591
    destination:
    - 50.7718891
    - -1.0924497
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 2880
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2880
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 2880
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2880
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2880
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 2880
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2880
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2880
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2880
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2880
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2880
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 2880
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 2880
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2880
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2880
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2880
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2880
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2880
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2880
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2880
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 2880
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 2880
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2880
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2880
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2880
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2880
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2880
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2880
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2880
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2880
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 2880
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2880
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2880
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 2880
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2880
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 2880
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2880
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2880
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2880
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2880
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 2880
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2880
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2880
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2880
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2880
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2880
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2880
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2880
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 2880
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2880
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2880
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 2880
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2880
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2880
- name: 235031618-meets-232002939-t2880
  description: 'MMSI 235031618 meets MMSI 232002939 2880 s into the recording (straight-line CPA 771 m in 334 s,
    2473 m apart); own ship stands for MMSI 235031618; 57 vessels replayed; left out: 2 recorded over only part
    of the time, 2 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.772602
    - -1.1195646
    heading: 56.0
    speed: 4.579
    destination:
    - 50.7888259
    - -1.1089963
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 2880
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2880
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 2880
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2880
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 2880
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2880
  - name: MMSI 232005270
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232005270
      start: 2880
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 2880
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 2880
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2880
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2880
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2880
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2880
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2880
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 2880
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 2880
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2880
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2880
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2880
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2880
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2880
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2880
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2880
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 2880
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2880
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2880
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 2880
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2880
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2880
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2880
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2880
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2880
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2880
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 2880
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2880
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2880
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 2880
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2880
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 2880
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2880
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2880
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2880
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2880
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 2880
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2880
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2880
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2880
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2880
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2880
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2880
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2880
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 2880
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2880
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2880
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 2880
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2880
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2880
- name: 234586000-meets-235082557-t2950
  description: 'MMSI 234586000 meets MMSI 235082557 2950 s into the recording (straight-line CPA 442 m in 579 s,
    3288 m apart); own ship stands for MMSI 234586000; 55 vessels replayed; left out: 2 recorded over only part
    of the time, 3 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7929442
    - -1.1119103
    heading: 166.88
    speed: 4.237
    destination:
    - 50.7667618
    - -1.0900935
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 2950
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2950
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 2950
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2950
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2950
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 2950
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2950
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2950
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2950
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2950
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2950
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 2950
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 2950
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2950
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2950
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2950
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2950
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2950
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2950
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2950
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 2950
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 2950
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2950
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2950
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2950
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2950
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2950
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2950
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2950
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 2950
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2950
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 2950
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2950
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2950
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 2950
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2950
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 2950
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2950
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2950
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2950
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2950
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 2950
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2950
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2950
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2950
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2950
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2950
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2950
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2950
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 2950
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2950
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2950
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 2950
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2950
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2950
- name: 235070763-meets-235082557-t2960
  description: 'MMSI 235070763 meets MMSI 235082557 2960 s into the recording (straight-line CPA 367 m in 524 s,
    3322 m apart); own ship stands for MMSI 235070763; 55 vessels replayed; left out: 2 recorded over only part
    of the time, 3 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7937132
    - -1.1123333
    heading: 177.72
    speed: 4.035
    destination:
    - 50.7674107
    - -1.0902927
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 2960
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 2960
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 2960
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 2960
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 2960
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 2960
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 2960
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 2960
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 2960
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 2960
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 2960
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 2960
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 2960
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 2960
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 2960
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 2960
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 2960
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 2960
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 2960
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 2960
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 2960
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 2960
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 2960
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 2960
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 2960
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 2960
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 2960
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 2960
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 2960
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 2960
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 2960
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 2960
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 2960
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 2960
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 2960
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 2960
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 2960
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 2960
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 2960
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 2960
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 2960
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 2960
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 2960
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 2960
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 2960
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 2960
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 2960
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 2960
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 2960
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 2960
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 2960
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 2960
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 2960
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 2960
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 2960
- name: 235061621-meets-235069877-t3050
  description: 'MMSI 235061621 meets MMSI 235069877 3050 s into the recording (straight-line CPA 851 m in 379 s,
    4623 m apart); own ship stands for MMSI 235061621; 55 vessels replayed; left out: 2 recorded over only part
    of the time, 3 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7907351
    - -1.1096939
    heading: 161.16
    speed: 4.116
    destination:
    - 50.7626363
    - -1.0895023
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 3050
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 3050
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 3050
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 3050
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 3050
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 3050
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 3050
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3050
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3050
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 3050
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3050
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 3050
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3050
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3050
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 3050
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 3050
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3050
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 3050
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3050
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3050
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 3050
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3050
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 3050
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3050
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3050
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3050
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 3050
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 3050
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 3050
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3050
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 3050
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 3050
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 3050
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3050
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 3050
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 3050
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 3050
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 3050
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3050
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 3050
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3050
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 3050
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3050
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3050
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3050
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3050
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3050
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3050
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3050
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 3050
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 3050
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3050
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 3050
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3050
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 3050
- name: 235013375-meets-235031618-t3260
  description: 'MMSI 235013375 meets MMSI 235031618 3260 s into the recording (straight-line CPA 571 m in 252 s,
    1403 m apart); own ship stands for MMSI 235013375; 55 vessels replayed; left out: 0 recorded over only part
    of the time, 3 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7918333
    - -1.1138456
    heading: 78.32
    speed: 5.703
    destination:
    - 50.7493333
    - -1.1105
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 3260
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 3260
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 3260
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 3260
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 3260
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 3260
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 3260
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 3260
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 3260
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3260
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3260
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 3260
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3260
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 3260
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3260
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3260
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 3260
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3260
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 3260
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3260
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3260
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 3260
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3260
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 3260
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3260
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 3260
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3260
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3260
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 3260
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 3260
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 3260
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3260
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 3260
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 3260
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 3260
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 3260
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3260
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 3260
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 3260
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 3260
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3260
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3260
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 3260
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3260
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3260
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3260
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3260
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3260
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3260
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3260
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 3260
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3260
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 3260
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3260
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 3260
- name: 235082557-meets-235013375-t3330
  description: 'MMSI 235082557 meets MMSI 235013375 3330 s into the recording (straight-line CPA 885 m in 163 s,
    1716 m apart); own ship stands for MMSI 235082557; 54 vessels replayed; left out: 0 recorded over only part
    of the time, 4 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7759844
    - -1.1248087
    heading: 40.21
    speed: 3.124
    destination:
    - 50.7894735
    - -1.111442
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 3330
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 3330
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 3330
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 3330
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 3330
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 3330
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 3330
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 3330
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3330
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3330
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 3330
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3330
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 3330
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 3330
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3330
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3330
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 3330
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 3330
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3330
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3330
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3330
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 3330
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3330
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 3330
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3330
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 3330
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3330
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3330
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 3330
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 3330
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 3330
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3330
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 3330
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 3330
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3330
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 3330
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 3330
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3330
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 3330
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3330
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 3330
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3330
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3330
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3330
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3330
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3330
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3330
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3330
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 3330
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 3330
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3330
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 3330
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3330
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 3330
- name: 234586000-meets-247007000-t3510
  description: 'MMSI 234586000 meets MMSI 247007000 3510 s into the recording (straight-line CPA 715 m in 596 s,
    2899 m apart); own ship stands for MMSI 234586000; 55 vessels replayed; left out: 0 recorded over only part
    of the time, 2 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7687783
    - -1.0901038
    heading: 178.8
    speed: 5.659
    destination:
    - 50.7429504
    - -1.083245
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 3510
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 3510
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 3510
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 3510
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 3510
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 3510
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 3510
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 3510
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3510
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3510
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 3510
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3510
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 3510
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3510
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3510
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 3510
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 3510
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3510
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 3510
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3510
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3510
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3510
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 3510
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3510
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3510
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3510
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 3510
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 3510
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 3510
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3510
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 3510
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 3510
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 3510
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3510
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 3510
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 3510
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 3510
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 3510
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3510
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 3510
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3510
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 3510
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3510
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3510
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3510
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3510
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3510
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3510
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3510
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 3510
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 3510
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3510
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 3510
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3510
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 3510
- name: 247007000-meets-234586000-t3510
  description: 'MMSI 247007000 meets MMSI 234586000 3510 s into the recording (straight-line CPA 715 m in 596 s,
    2899 m apart); own ship stands for MMSI 247007000; 43 vessels replayed; left out: 0 recorded over only part
    of the time, 1 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7527427
    - -1.1224833
    heading: 122.66
    speed: 3.571
    destination:
    - 50.745657
    - -1.0993874
  vessels:
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 3510
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 3510
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 3510
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3510
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3510
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3510
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 3510
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3510
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3510
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3510
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 3510
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3510
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3510
  - name: MMSI 235031617
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031617
      start: 3510
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3510
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3510
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 3510
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3510
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3510
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 3510
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 3510
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 3510
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3510
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 3510
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 3510
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 3510
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3510
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 3510
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 3510
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 3510
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3510
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 3510
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3510
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3510
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3510
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3510
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3510
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3510
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3510
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3510
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3510
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3510
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 3510
- name: 235070763-meets-235024149-t3730
  description: 'MMSI 235070763 meets MMSI 235024149 3730 s into the recording (straight-line CPA 49 m in 569 s,
    3888 m apart); own ship stands for MMSI 235070763; 53 vessels replayed; left out: 0 recorded over only part
    of the time, 4 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7647475
    - -1.0893333
    heading: 2.0
    speed: 6.042
    destination:
    - 50.791343
    - -1.1100882
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 3730
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 3730
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 3730
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 3730
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 3730
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 3730
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 3730
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 3730
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3730
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3730
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 3730
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3730
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 3730
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3730
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3730
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 3730
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 3730
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3730
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 3730
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3730
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3730
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3730
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 3730
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3730
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3730
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3730
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 3730
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3730
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 3730
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 3730
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 3730
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3730
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 3730
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 3730
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 3730
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 3730
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3730
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 3730
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3730
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 3730
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3730
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3730
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3730
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3730
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3730
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3730
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3730
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 3730
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 3730
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3730
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 3730
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3730
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 3730
- name: 235082557-meets-235070763-t3790
  description: 'MMSI 235082557 meets MMSI 235070763 3790 s into the recording (straight-line CPA 598 m in 566 s,
    2620 m apart); own ship stands for MMSI 235082557; 52 vessels replayed; left out: 0 recorded over only part
    of the time, 6 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7858629
    - -1.1139032
    heading: 36.28
    speed: 3.413
    destination:
    - 50.8027569
    - -1.1158006
  vessels:
  - name: MMSI 212368000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212368000
      start: 3790
  - name: MMSI 212890000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 212890000
      start: 3790
  - name: MMSI 227273000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 227273000
      start: 3790
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 3790
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 3790
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 3790
  - name: MMSI 234234000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234234000
      start: 3790
  - name: MMSI 234586000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 234586000
      start: 3790
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3790
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3790
  - name: MMSI 235005246
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235005246
      start: 3790
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3790
  - name: MMSI 235008229
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235008229
      start: 3790
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3790
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3790
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 3790
  - name: MMSI 235016787
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235016787
      start: 3790
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3790
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3790
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3790
  - name: MMSI 235031303
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031303
      start: 3790
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3790
  - name: MMSI 235051664
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235051664
      start: 3790
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3790
  - name: MMSI 235061621
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235061621
      start: 3790
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3790
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3790
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 3790
  - name: MMSI 235069697
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069697
      start: 3790
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 3790
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3790
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 3790
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 3790
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3790
  - name: MMSI 235074416
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074416
      start: 3790
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 3790
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3790
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 3790
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3790
  - name: MMSI 235099969
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235099969
      start: 3790
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3790
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3790
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3790
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3790
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3790
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3790
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3790
  - name: MMSI 245188000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 245188000
      start: 3790
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 3790
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3790
  - name: MMSI 306354000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 306354000
      start: 3790
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3790
- name: 234586000-meets-235013375-t3830
  description: 'MMSI 234586000 meets MMSI 235013375 3830 s into the recording (straight-line CPA 442 m in 569 s,
    1580 m apart); own ship stands for MMSI 234586000; 46 vessels replayed; left out: 0 recorded over only part
    of the time, 1 alongside her'
  frame: latlon
  centre:
  - 50.7
  - -1.06
  max_steps: 900
  land: coastline
  agent:
    position:
    - 50.7534899
    - -1.090359
    heading: 183.75
    speed: 3.544
    destination:
    - 50.7286967
    - -1.0511361
  vessels:
  - name: MMSI 232002833
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002833
      start: 3830
  - name: MMSI 232002939
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002939
      start: 3830
  - name: MMSI 232002940
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 232002940
      start: 3830
  - name: MMSI 235003665
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003665
      start: 3830
  - name: MMSI 235003790
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235003790
      start: 3830
  - name: MMSI 235004036
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235004036
      start: 3830
  - name: MMSI 235007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007000
      start: 3830
  - name: MMSI 235007473
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235007473
      start: 3830
  - name: MMSI 235010000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235010000
      start: 3830
  - name: MMSI 235012040
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235012040
      start: 3830
  - name: MMSI 235013375
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235013375
      start: 3830
  - name: MMSI 235017506
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235017506
      start: 3830
  - name: MMSI 235024149
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235024149
      start: 3830
  - name: MMSI 235027329
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235027329
      start: 3830
  - name: MMSI 235028911
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235028911
      start: 3830
  - name: MMSI 235031618
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235031618
      start: 3830
  - name: MMSI 235059574
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235059574
      start: 3830
  - name: MMSI 235062769
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062769
      start: 3830
  - name: MMSI 235062865
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235062865
      start: 3830
  - name: MMSI 235064777
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235064777
      start: 3830
  - name: MMSI 235069875
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069875
      start: 3830
  - name: MMSI 235069877
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235069877
      start: 3830
  - name: MMSI 235070762
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070762
      start: 3830
  - name: MMSI 235070763
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235070763
      start: 3830
  - name: MMSI 235072654
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072654
      start: 3830
  - name: MMSI 235072757
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235072757
      start: 3830
  - name: MMSI 235073221
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235073221
      start: 3830
  - name: MMSI 235074703
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235074703
      start: 3830
  - name: MMSI 235082557
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235082557
      start: 3830
  - name: MMSI 235083854
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083854
      start: 3830
  - name: MMSI 235083855
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083855
      start: 3830
  - name: MMSI 235083856
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235083856
      start: 3830
  - name: MMSI 235086588
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235086588
      start: 3830
  - name: MMSI 235104018
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104018
      start: 3830
  - name: MMSI 235104062
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104062
      start: 3830
  - name: MMSI 235104222
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235104222
      start: 3830
  - name: MMSI 235105058
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235105058
      start: 3830
  - name: MMSI 235109032
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109032
      start: 3830
  - name: MMSI 235109129
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109129
      start: 3830
  - name: MMSI 235109172
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 235109172
      start: 3830
  - name: MMSI 236112059
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 236112059
      start: 3830
  - name: MMSI 247007000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 247007000
      start: 3830
  - name: MMSI 249050000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 249050000
      start: 3830
  - name: MMSI 250001815
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 250001815
      start: 3830
  - name: MMSI 311758000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311758000
      start: 3830
  - name: MMSI 311855000
    track:
      ais: ais/SolentAIS_20160112_130211.csv
      mmsi: 311855000
      start: 3830
