key: test_routes/noon1/route01
frames: 21
finished: true
collisions: 0
off_road: 0
stops: 0
windows:
- kind: straight
  start: 298
  scored: 9
  folder: route01_0298_straight
