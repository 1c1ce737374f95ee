key: test_routes/night2/route00
frames: 35
finished: true
collisions: 0
off_road: 0
stops: 3
windows:
- kind: stop
  start: 121
  scored: 2
  folder: route00_0121_stop
- kind: straight
  start: 376
  scored: 9
  folder: route00_0376_straight
