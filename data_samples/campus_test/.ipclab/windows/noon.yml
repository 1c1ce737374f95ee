noon0/route00:
- kind: straight
  start: 74
  scored: 9
  route_index: 2
- kind: obstacle
  start: 104
  scored: 4
  route_index: 3
noon1/route00:
- kind: straight
  start: 225
  scored: 9
  route_index: 6
- kind: right
  start: 303
  scored: 7
  route_index: 8
noon2/route00:
- kind: straight
  start: 377
  scored: 9
  route_index: 10
noon0/route01:
- kind: left
  start: 124
  scored: 7
  route_index: 4
- kind: straight
  start: 157
  scored: 9
  route_index: 4
noon1/route01:
- kind: straight
  start: 298
  scored: 9
  route_index: 8
noon2/route01:
- kind: stop
  start: 306
  scored: 2
  route_index: 9
- kind: straight
  start: 444
  scored: 9
  route_index: 12
