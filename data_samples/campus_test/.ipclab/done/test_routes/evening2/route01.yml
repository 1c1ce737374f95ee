key: test_routes/evening2/route01
frames: 21
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: straight
  start: 442
  scored: 9
  folder: route01_0442_straight
