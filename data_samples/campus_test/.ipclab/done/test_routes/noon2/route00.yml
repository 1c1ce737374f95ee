key: test_routes/noon2/route00
frames: 21
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: straight
  start: 377
  scored: 9
  folder: route00_0377_straight
