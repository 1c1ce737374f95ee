key: test_routes/evening1/route00
frames: 40
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: straight
  start: 225
  scored: 9
  folder: route00_0225_straight
- kind: right
  start: 312
  scored: 7
  folder: route00_0312_right
