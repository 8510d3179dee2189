world: office-floor-s7.yaml
directions:
- id: office-floor-s7-d1
  text: walk to the desk, go towards the elevator, go to the trash can, head to the fridge.
  start: {x: 18.0, y: 19.0, theta: 3.141593}
  path: [g7_3, g7_4, g7_5, g7_6, g6_7, g6_6, g6_5, g7_4, g8_3, g9_3, g10_2, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_0,
    g16_-1, g16_-2, g17_-3, g17_-4, g17_-5, g17_-6, g17_-7, g18_-7, g17_-7, g17_-6, g17_-5, g17_-4, g17_-3, g17_-2, g17_-1,
    g17_0, g18_0, g19_1, g19_2, g20_3, g21_4, g22_5, g23_6, g24_7]
  segments:
  - [0, 4]
  - [4, 20]
  - [20, 25]
  - [25, 41]
  landmarks: [desk10, elevator1, trash_can2, refrigerator1]
- id: office-floor-s7-d2
  text: go straight to the table, go towards the intersection, head to the trash.
  start: {x: 7.0, y: 16.0, theta: 1.570796}
  path: [g-4_0, g-3_1, g-3_2, g-3_3, g-4_3, g-5_4, g-6_5, g-6_6, g-6_7, g-6_8, g-6_7, g-6_6, g-6_5, g-5_4, g-4_3, g-3_3, g-3_2,
    g-3_1, g-3_0, g-3_1, g-3_2, g-3_3, g-3_4]
  segments:
  - [0, 9]
  - [9, 18]
  - [18, 22]
  landmarks: [table3, intersection1, trash_can3]
- id: office-floor-s7-d3
  text: go into the lounge, turn right, turn left.
  start: {x: 19.0, y: 8.0, theta: 3.141593}
  path: [g8_-8, g7_-8, g6_-8, g5_-8, g4_-8, g3_-8, g2_-8, g1_-8, g0_-8, g-1_-8, g-2_-8, g-3_-8, g-4_-8, g-5_-8, g-6_-8, g-7_-8,
    g-7_-9, g-8_-9, g-9_-9, g-10_-9, g-10_-10, g-10_-11]
  segments:
  - [0, 16]
  - [16, 19]
  - [19, 21]
  landmarks: [room1, null, null]
- id: office-floor-s7-d4
  text: walk towards the fridge, head to the door after the microwave, walk towards the door that is after the elevator.
  start: {x: 28.0, y: 22.0, theta: -1.570796}
  path: [g17_6, g17_5, g17_4, g17_3, g17_2, g17_1, g18_1, g19_1, g19_2, g20_3, g21_4, g22_5, g23_6, g24_7, g23_7, g22_7, g21_7,
    g20_6, g19_5, g18_4, g18_3, g19_2, g19_1, g18_1, g17_0, g17_-1, g17_-2, g17_-3, g17_-4]
  segments:
  - [0, 13]
  - [13, 21]
  - [21, 28]
  landmarks: [refrigerator1, door17, door11]
- id: office-floor-s7-d5
  text: turn left, go through the door.
  start: {x: 31.0, y: 14.0, theta: 3.141593}
  path: [g20_-2, g20_-3, g20_-4, g19_-4, g18_-4, g17_-4, g16_-4]
  segments:
  - [0, 2]
  - [2, 6]
  landmarks: [null, door11]
- id: office-floor-s7-d6
  text: turn right, turn left.
  start: {x: 10.0, y: 2.0, theta: 0.0}
  path: [g-1_-14, g-1_-15, g-1_-16, g0_-16, g1_-16]
  segments:
  - [0, 2]
  - [2, 4]
  landmarks: [null, null]
- id: office-floor-s7-d7
  text: go through the door, walk to the door after the elevator, continue past the seats.
  start: {x: 15.0, y: 9.0, theta: 3.141593}
  path: [g4_-7, g3_-7, g3_-6, g3_-5, g3_-6, g3_-7, g4_-7, g5_-7, g6_-7, g7_-7, g8_-7, g9_-7, g10_-7, g11_-7, g12_-7, g13_-7,
    g14_-7, g15_-7, g16_-7, g16_-6, g16_-5, g16_-4, g17_-3, g17_-2, g17_-1, g17_0, g18_0, g19_1, g20_1, g21_1, g22_1, g23_1,
    g24_1, g25_1, g26_1]
  segments:
  - [0, 3]
  - [3, 27]
  - [27, 34]
  landmarks: [door9, door17, couch1]
- id: office-floor-s7-d8
  text: go through the door, turn right, head to the desk, walk to the table.
  start: {x: 1.0, y: 8.0, theta: 3.141593}
  path: [g-10_-8, g-10_-7, g-10_-6, g-10_-5, g-9_-5, g-8_-5, g-7_-5, g-8_-5, g-9_-4, g-10_-3, g-10_-4, g-10_-5, g-10_-6, g-10_-7,
    g-9_-7, g-8_-7, g-7_-8, g-7_-9, g-8_-10, g-9_-11, g-10_-12]
  segments:
  - [0, 3]
  - [3, 6]
  - [6, 9]
  - [9, 20]
  landmarks: [door7, null, desk4, table1]
- id: office-floor-s7-d9
  text: walk towards the elevator, walk towards the refrigerator, go through the door.
  start: {x: 18.0, y: 24.0, theta: 0.0}
  path: [g7_8, g7_7, g7_6, g7_5, g7_4, g8_3, g9_3, g9_2, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_0, g16_-1, g16_-2,
    g17_-3, g17_-2, g17_-1, g17_0, g18_0, g19_1, g19_2, g20_3, g21_4, g22_5, g23_6, g24_7, g23_6, g22_5, g21_4, g20_3, g19_2,
    g19_1, g19_0]
  segments:
  - [0, 17]
  - [17, 28]
  - [28, 35]
  landmarks: [elevator1, refrigerator1, door17]
- id: office-floor-s7-d10
  text: head to the trash, go past the elevator, go through the door, turn right.
  start: {x: 22.0, y: 5.0, theta: 0.0}
  path: [g11_-11, g12_-11, g13_-11, g14_-11, g15_-10, g16_-10, g16_-9, g17_-8, g18_-7, g17_-7, g17_-6, g17_-5, g17_-4, g17_-3,
    g17_-2, g17_-1, g17_0, g18_0, g19_1, g19_2, g19_3, g20_3, g21_3]
  segments:
  - [0, 8]
  - [8, 16]
  - [16, 20]
  - [20, 22]
  landmarks: [trash_can2, elevator1, door17, null]
- id: office-floor-s7-d11
  text: go towards the couch, walk towards the table, go through the door, turn left.
  start: {x: 6.0, y: 8.0, theta: 0.0}
  path: [g-5_-8, g-6_-8, g-7_-8, g-7_-9, g-8_-9, g-9_-9, g-9_-10, g-9_-11, g-10_-12, g-9_-11, g-8_-10, g-7_-9, g-7_-8, g-7_-7,
    g-8_-7, g-9_-7, g-10_-7, g-11_-7]
  segments:
  - [0, 5]
  - [5, 8]
  - [8, 13]
  - [13, 17]
  landmarks: [couch2, table1, door1, null]
- id: office-floor-s7-d12
  text: walk into the bathroom, go past the elevator, go through the door, walk past the sofa, walk to the microwave.
  start: {x: 25.0, y: 2.0, theta: -1.570796}
  path: [g14_-14, g14_-13, g14_-12, g14_-11, g15_-10, g16_-10, g16_-9, g17_-8, g18_-8, g19_-8, g20_-8, g21_-8, g22_-8, g23_-8,
    g24_-8, g24_-9, g24_-8, g23_-8, g22_-8, g21_-8, g20_-8, g19_-8, g18_-8, g17_-7, g17_-6, g17_-5, g17_-4, g17_-3, g17_-2,
    g17_-1, g17_0, g18_0, g19_1, g19_2, g19_3, g19_2, g19_1, g20_1, g21_1, g22_1, g23_1, g24_1, g25_1, g24_1, g23_1, g22_1,
    g21_1, g20_1, g19_1, g19_2, g19_3, g18_4]
  segments:
  - [0, 15]
  - [15, 30]
  - [30, 34]
  - [34, 42]
  - [42, 51]
  landmarks: [room6, elevator1, door17, couch1, microwave1]
- id: office-floor-s7-d13
  text: turn right, walk into the conference room.
  start: {x: 14.0, y: 19.0, theta: 3.141593}
  path: [g3_3, g3_4, g3_5, g3_4, g3_3, g2_2, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-2_2, g-3_3, g-4_3]
  segments:
  - [0, 2]
  - [2, 13]
  landmarks: [null, room13]
- id: office-floor-s7-d14
  text: go through the door near the microwave.
  start: {x: 23.0, y: 9.0, theta: 3.141593}
  path: [g12_-7, g13_-7, g14_-7, g15_-7, g16_-7, g16_-6, g16_-5, g16_-4, g16_-3, g16_-2, g16_-1, g17_0, g18_0, g19_1, g19_2,
    g19_3]
  segments:
  - [0, 15]
  landmarks: [door17]
- id: office-floor-s7-d15
  text: go towards the cabinet, go through the door, go to the water fountain, go to the printer, walk to the stair.
  start: {x: 15.0, y: 3.0, theta: 0.0}
  path: [g4_-13, g5_-13, g6_-13, g7_-14, g8_-14, g9_-14, g10_-14, g10_-13, g10_-12, g10_-11, g10_-10, g10_-9, g10_-8, g10_-7,
    g10_-6, g10_-5, g10_-4, g10_-3, g10_-2, g10_-1, g10_0, g10_1, g10_2, g10_3, g10_4, g10_5, g10_6, g9_7, g9_6, g9_5, g9_4,
    g9_3, g9_2, g9_1, g8_1, g7_1, g6_1, g5_1, g4_1, g3_1, g2_1, g1_1, g0_1, g-1_1, g-2_0, g-2_-1, g-1_-2, g-2_-1, g-2_0, g-3_0,
    g-4_0, g-5_0, g-6_1]
  segments:
  - [0, 3]
  - [3, 6]
  - [6, 27]
  - [27, 46]
  - [46, 52]
  landmarks: [cabinet4, door3, water_fountain1, printer1, stairs1]
- id: office-floor-s7-d16
  text: turn left, go to the elevator, walk straight to the printer.
  start: {x: 39.0, y: 4.0, theta: 1.570796}
  path: [g28_-12, g27_-12, g26_-12, g25_-12, g25_-11, g25_-10, g24_-9, g24_-8, g23_-8, g22_-8, g21_-8, g20_-7, g19_-7, g18_-7,
    g17_-7, g17_-6, g17_-5, g17_-4, g17_-3, g17_-2, g17_-1, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g8_0, g7_0,
    g6_0, g5_0, g4_0, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-2_-1, g-1_-2]
  segments:
  - [0, 3]
  - [3, 18]
  - [18, 41]
  landmarks: [null, elevator1, printer1]
- id: office-floor-s7-d17
  text: turn right to the water fountain, go through the door near the elevator.
  start: {x: 19.0, y: 8.0, theta: 3.141593}
  path: [g8_-8, g9_-7, g9_-6, g9_-5, g9_-4, g9_-3, g9_-2, g9_-1, g9_0, g9_1, g9_2, g9_3, g9_4, g9_5, g9_6, g9_7, g9_6, g9_5,
    g9_4, g9_3, g9_2, g10_1, g11_1, g12_0, g13_0, g14_0, g15_0, g16_0, g16_-1, g16_-2, g16_-3, g17_-4, g18_-4, g19_-4]
  segments:
  - [0, 15]
  - [15, 33]
  landmarks: [water_fountain1, door11]
- id: office-floor-s7-d18
  text: head to the fountain, walk towards the sofa, go to the kitchen.
  start: {x: 24.0, y: 19.0, theta: -1.570796}
  path: [g13_3, g12_3, g11_3, g10_3, g10_4, g10_5, g10_6, g9_7, g9_6, g9_5, g9_4, g9_3, g9_2, g10_1, g11_1, g12_1, g13_1,
    g14_1, g15_1, g16_1, g17_1, g18_1, g19_1, g20_1, g21_1, g22_1, g23_1, g22_1, g21_1, g20_1, g19_1, g19_2]
  segments:
  - [0, 7]
  - [7, 26]
  - [26, 31]
  landmarks: [water_fountain1, couch1, room17]
- id: office-floor-s7-d19
  text: turn right, walk into the lounge, turn right.
  start: {x: 11.0, y: 1.0, theta: 3.141593}
  path: [g0_-15, g0_-14, g0_-13, g0_-12, g0_-11, g0_-10, g-1_-9, g-1_-8, g-2_-8, g-3_-8, g-4_-8, g-5_-8, g-6_-8, g-7_-8, g-7_-9,
    g-8_-9, g-9_-9]
  segments:
  - [0, 4]
  - [4, 14]
  - [14, 16]
  landmarks: [null, room1, null]
- id: office-floor-s7-d20
  text: turn left, walk towards the elevator, head to the table.
  start: {x: 18.0, y: 0.0, theta: 1.570796}
  path: [g7_-16, g6_-16, g5_-16, g6_-16, g7_-15, g8_-14, g9_-14, g9_-13, g10_-12, g10_-11, g10_-10, g10_-9, g10_-8, g11_-8,
    g12_-8, g13_-8, g14_-8, g15_-8, g16_-7, g16_-6, g16_-5, g16_-4, g17_-3, g17_-2, g17_-1, g17_0, g18_0, g19_1, g19_2, g19_3]
  segments:
  - [0, 2]
  - [2, 22]
  - [22, 29]
  landmarks: [null, elevator1, table4]
- id: office-floor-s7-d21
  text: turn left, turn right, go through the door.
  start: {x: 14.0, y: 12.0, theta: -1.570796}
  path: [g3_-4, g4_-4, g5_-4, g6_-4, g7_-4, g7_-5, g7_-6, g6_-6, g5_-6, g4_-6, g3_-6, g3_-7, g3_-8]
  segments:
  - [0, 4]
  - [4, 6]
  - [6, 12]
  landmarks: [null, null, door9]
- id: office-floor-s7-d22
  text: go through the door, go to the copy room, continue past the tank.
  start: {x: 17.0, y: 22.0, theta: 1.570796}
  path: [g6_6, g6_5, g7_4, g8_3, g9_3, g10_3, g10_2, g9_1, g8_1, g7_1, g6_1, g5_1, g4_1, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0,
    g-2_-1, g-2_0, g-3_0, g-4_0, g-5_0, g-6_0, g-7_0, g-8_0, g-9_0]
  segments:
  - [0, 5]
  - [5, 19]
  - [19, 27]
  landmarks: [door15, room8, tank1]
- id: office-floor-s7-d23
  text: turn right, walk to the elevator.
  start: {x: 16.0, y: 21.0, theta: 0.0}
  path: [g5_5, g5_4, g5_3, g5_2, g6_2, g7_2, g8_3, g9_3, g9_2, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_0, g16_-1, g16_-2,
    g17_-3]
  segments:
  - [0, 3]
  - [3, 18]
  landmarks: [null, elevator1]
- id: office-floor-s7-d24
  text: turn left, walk towards the desk.
  start: {x: 26.0, y: 2.0, theta: 3.141593}
  path: [g15_-14, g15_-15, g15_-16, g15_-15, g15_-14, g15_-13, g15_-12, g14_-11]
  segments:
  - [0, 2]
  - [2, 7]
  landmarks: [null, desk3]
