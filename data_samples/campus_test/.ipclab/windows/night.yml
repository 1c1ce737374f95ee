night0/route00:
- kind: straight
  start: 74
  scored: 9
  route_index: 2
- kind: obstacle
  start: 103
  scored: 4
  route_index: 3
night1/route00:
- kind: straight
  start: 221
  scored: 9
  route_index: 6
- kind: right
  start: 303
  scored: 7
  route_index: 8
night2/route00:
- kind: stop
  start: 121
  scored: 2
  route_index: 3
- kind: straight
  start: 376
  scored: 9
  route_index: 10
night0/route01:
- kind: left
  start: 116
  scored: 7
  route_index: 4
- kind: straight
  start: 159
  scored: 9
  route_index: 5
night1/route01:
- kind: straight
  start: 294
  scored: 9
  route_index: 8
night2/route01:
- kind: straight
  start: 451
  scored: 9
  route_index: 12
