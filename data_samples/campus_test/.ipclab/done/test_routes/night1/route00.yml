key: test_routes/night1/route00
frames: 40
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: straight
  start: 221
  scored: 9
  folder: route00_0221_straight
- kind: right
  start: 303
  scored: 7
  folder: route00_0303_right
