key: test_routes/evening2/route00
frames: 35
finished: true
collisions: 0
off_road: 0
stops: 8
windows:
- kind: straight
  start: 378
  scored: 9
  folder: route00_0378_straight
- kind: stop
  start: 421
  scored: 2
  folder: route00_0421_stop
