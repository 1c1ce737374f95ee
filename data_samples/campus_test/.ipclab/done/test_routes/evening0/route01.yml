key: test_routes/evening0/route01
frames: 40
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: left
  start: 116
  scored: 7
  folder: route01_0116_left
- kind: straight
  start: 153
  scored: 9
  folder: route01_0153_straight
