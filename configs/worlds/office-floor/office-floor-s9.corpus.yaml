world: office-floor-s9.yaml
directions:
- id: office-floor-s9-d1
  text: go through the door, walk towards the door that is after the staircase.
  start: {x: 20.0, y: 8.0, theta: 3.141593}
  path: [g-2_0, g-3_0, g-3_-1, g-3_-2, g-3_-1, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_1, g3_2, g3_3, g3_4, g3_5, g3_6,
    g4_7, g4_8]
  segments:
  - [0, 3]
  - [3, 18]
  landmarks: [door4, door11]
- id: office-floor-s9-d2
  text: walk into the conference room, go to the office.
  start: {x: 12.0, y: 19.0, theta: 0.0}
  path: [g-10_11, g-10_12, g-10_13, g-10_14, g-10_15, g-10_16, g-9_16, g-10_16, g-11_16, g-12_16]
  segments:
  - [0, 6]
  - [6, 9]
  landmarks: [room14, room13]
- id: office-floor-s9-d3
  text: go through the door, turn right to the microwave.
  start: {x: 31.0, y: 0.0, theta: 3.141593}
  path: [g9_-8, g8_-8, g7_-7, g6_-6, g5_-5, g4_-5, g3_-5, g3_-4, g3_-3, g3_-2, g3_-1, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0,
    g-3_0, g-4_0, g-5_0, g-6_0, g-7_0, g-8_0, g-9_0, g-10_0, g-10_-1, g-11_-2]
  segments:
  - [0, 6]
  - [6, 26]
  landmarks: [door6, microwave1]
- id: office-floor-s9-d4
  text: walk towards the door that is after the staircase, walk into the copy room, walk towards the intersection, walk to
    the stairs, go to the table.
  start: {x: 26.0, y: 22.0, theta: -1.570796}
  path: [g4_14, g4_13, g4_12, g4_11, g4_10, g4_9, g4_8, g4_7, g4_6, g3_5, g3_6, g3_7, g3_8, g3_9, g3_10, g2_10, g1_10, g0_10,
    g-1_10, g-2_10, g-3_10, g-4_10, g-5_10, g-6_10, g-7_10, g-8_10, g-8_9, g-8_10, g-9_10, g-10_10, g-11_10, g-10_10, g-9_10,
    g-8_10, g-7_10, g-6_10, g-5_10, g-4_10, g-3_10, g-2_10, g-1_10, g0_10, g1_10, g2_10, g3_10, g3_9, g3_8, g4_7, g4_8, g5_8,
    g6_7, g7_6]
  segments:
  - [0, 9]
  - [9, 26]
  - [26, 30]
  - [30, 47]
  - [47, 51]
  landmarks: [door10, room9, intersection1, stairs1, table2]
- id: office-floor-s9-d5
  text: go to the table, turn right.
  start: {x: 29.0, y: 25.0, theta: 3.141593}
  path: [g7_17, g7_16, g7_15, g6_14, g5_13, g4_13, g4_12, g4_11, g4_10, g4_9, g4_8, g5_8, g6_7, g7_6, g6_5, g5_4]
  segments:
  - [0, 13]
  - [13, 15]
  landmarks: [table2, null]
- id: office-floor-s9-d6
  text: turn left, go through the door, turn right, go through the door.
  start: {x: 3.0, y: 5.0, theta: 1.570796}
  path: [g-19_-3, g-20_-3, g-21_-3, g-20_-3, g-19_-2, g-18_-1, g-18_0, g-18_1, g-17_1, g-16_1, g-15_0, g-15_-1, g-15_-2]
  segments:
  - [0, 2]
  - [2, 7]
  - [7, 9]
  - [9, 12]
  landmarks: [null, door1, null, door2]
- id: office-floor-s9-d7
  text: go to the cabinet, go into the kitchen.
  start: {x: 21.0, y: 17.0, theta: 0.0}
  path: [g-1_9, g0_8, g1_7, g2_6, g2_5, g3_5, g3_4, g3_3, g3_2, g3_1, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1,
    g-6_1, g-7_1, g-8_1, g-9_1, g-10_0, g-10_-1]
  segments:
  - [0, 3]
  - [3, 23]
  landmarks: [cabinet10, room3]
- id: office-floor-s9-d8
  text: turn right, turn right, walk towards the printer, go through the door.
  start: {x: 14.0, y: 24.0, theta: -1.570796}
  path: [g-8_16, g-9_16, g-10_16, g-10_17, g-10_18, g-10_17, g-10_16, g-10_15, g-10_14, g-10_13, g-10_12, g-10_11, g-9_11,
    g-8_10, g-8_9, g-8_8, g-8_7, g-8_6, g-8_5, g-9_4, g-10_3, g-10_4, g-10_5, g-10_6, g-10_7, g-9_8, g-8_9, g-8_10, g-8_11]
  segments:
  - [0, 2]
  - [2, 4]
  - [4, 20]
  - [20, 28]
  landmarks: [null, null, printer1, door9]
- id: office-floor-s9-d9
  text: walk into the lounge.
  start: {x: 25.0, y: 7.0, theta: -1.570796}
  path: [g3_-1, g3_0, g3_1, g3_2, g3_3, g3_4, g3_5, g3_6, g3_7, g4_8, g5_8]
  segments:
  - [0, 10]
  landmarks: [room11]
- id: office-floor-s9-d10
  text: go through the door, continue past the water fountain, head to the table.
  start: {x: 21.0, y: 4.0, theta: 0.0}
  path: [g-1_-4, g0_-5, g1_-6, g2_-7, g3_-7, g4_-7, g4_-6, g4_-5, g4_-4, g4_-3, g4_-2, g4_-1, g4_0, g5_0, g6_0, g7_0, g8_0,
    g9_0, g8_0, g7_0, g6_0, g5_0, g4_1, g4_2, g4_3, g4_4, g4_5, g4_6, g4_7, g4_8, g5_8, g6_7, g7_6]
  segments:
  - [0, 5]
  - [5, 17]
  - [17, 32]
  landmarks: [door5, water_fountain1, table2]
- id: office-floor-s9-d11
  text: walk to the stairs, go through the door, go into the bathroom.
  start: {x: 17.0, y: 5.0, theta: 3.141593}
  path: [g-5_-3, g-4_-2, g-3_-1, g-3_0, g-2_0, g-1_0, g0_1, g1_1, g2_1, g3_1, g3_2, g3_3, g3_4, g3_5, g3_6, g4_7, g4_8, g5_8,
    g6_8, g5_8, g4_8, g4_9, g4_10, g4_11, g4_12, g4_13, g4_14, g3_15, g2_15]
  segments:
  - [0, 15]
  - [15, 18]
  - [18, 28]
  landmarks: [stairs1, door11, room15]
- id: office-floor-s9-d12
  text: turn right, walk towards the cabinets.
  start: {x: 19.0, y: 24.0, theta: -1.570796}
  path: [g-3_16, g-4_16, g-5_16, g-6_16, g-7_16, g-8_16, g-9_16, g-10_16, g-11_16, g-12_16, g-13_16, g-14_15]
  segments:
  - [0, 3]
  - [3, 11]
  landmarks: [null, cabinet11]
- id: office-floor-s9-d13
  text: walk towards the whiteboard, walk to the table.
  start: {x: 13.0, y: 18.0, theta: 0.0}
  path: [g-9_10, g-10_11, g-10_12, g-10_13, g-10_14, g-10_15, g-10_16, g-9_16, g-8_15, g-8_14, g-8_13, g-8_12, g-8_13, g-8_14,
    g-8_15]
  segments:
  - [0, 11]
  - [11, 14]
  landmarks: [whiteboard4, table4]
- id: office-floor-s9-d14
  text: go through the door, turn left to the water fountain, walk towards the table, turn right, go through the door.
  start: {x: 3.0, y: 1.0, theta: 1.570796}
  path: [g-19_-7, g-19_-6, g-19_-5, g-19_-4, g-19_-3, g-19_-2, g-18_-1, g-18_0, g-18_1, g-19_1, g-20_1, g-21_1, g-22_0, g-21_0,
    g-20_0, g-19_0, g-18_0, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-10_-1, g-10_-2, g-10_-3, g-10_-4,
    g-10_-5, g-10_-6, g-10_-7, g-11_-7, g-12_-7, g-12_-6, g-12_-5, g-12_-4, g-12_-3, g-11_-2, g-10_-1, g-10_0, g-10_1]
  segments:
  - [0, 8]
  - [8, 12]
  - [12, 31]
  - [31, 33]
  - [33, 41]
  landmarks: [door1, water_fountain2, table1, null, door3]
- id: office-floor-s9-d15
  text: go straight to the printer, go towards the door that is after the stair, walk towards the table, turn left, continue
    past the stair.
  start: {x: 0.0, y: 18.0, theta: 0.0}
  path: [g-22_10, g-21_10, g-20_10, g-19_10, g-18_10, g-17_10, g-16_10, g-15_10, g-14_10, g-13_10, g-12_10, g-11_10, g-10_10,
    g-9_10, g-8_10, g-8_9, g-8_8, g-8_7, g-8_6, g-8_5, g-9_4, g-10_3, g-10_4, g-10_5, g-10_6, g-10_7, g-9_8, g-8_9, g-8_10,
    g-7_10, g-6_10, g-5_10, g-4_10, g-3_10, g-2_10, g-1_10, g0_10, g1_10, g2_10, g3_10, g3_9, g3_8, g4_7, g4_6, g3_5, g3_6,
    g3_7, g4_8, g5_8, g6_7, g7_6, g8_7, g9_8, g10_9, g9_9, g8_9, g7_9, g6_9, g5_8, g4_8, g4_7, g4_6, g4_5]
  segments:
  - [0, 21]
  - [21, 44]
  - [44, 50]
  - [50, 53]
  - [53, 62]
  landmarks: [printer1, door10, table2, null, stairs1]
- id: office-floor-s9-d16
  text: walk towards the microwave, turn left, walk towards the stairs, go past the trash.
  start: {x: 23.0, y: 16.0, theta: 3.141593}
  path: [g1_8, g1_7, g1_6, g2_5, g3_5, g3_4, g3_3, g3_2, g3_1, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1, g-6_1,
    g-7_1, g-8_1, g-9_1, g-10_0, g-10_-1, g-11_-2, g-10_-3, g-9_-4, g-9_-3, g-9_-2, g-10_-1, g-10_0, g-9_0, g-8_0, g-7_0,
    g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_1, g3_2, g3_3, g3_4, g3_5, g3_6, g4_7, g4_6, g4_5, g4_4,
    g4_3]
  segments:
  - [0, 23]
  - [23, 25]
  - [25, 48]
  - [48, 52]
  landmarks: [microwave1, null, stairs1, trash_can1]
- id: office-floor-s9-d17
  text: walk to the door after the staircase, walk towards the fountain.
  start: {x: 18.0, y: 15.0, theta: 1.570796}
  path: [g-4_7, g-3_7, g-2_7, g-1_7, g0_7, g1_6, g2_5, g3_5, g3_6, g4_7, g4_8, g4_7, g4_6, g4_5, g4_4, g4_3, g4_2, g4_1, g5_1,
    g6_1, g7_0]
  segments:
  - [0, 10]
  - [10, 20]
  landmarks: [door11, water_fountain1]
- id: office-floor-s9-d18
  text: walk towards the door after the stairs.
  start: {x: 24.0, y: 22.0, theta: 1.570796}
  path: [g2_14, g2_15, g3_15, g3_14, g3_13, g3_12, g3_11, g3_10, g3_9, g3_8, g4_7, g4_6, g3_5]
  segments:
  - [0, 12]
  landmarks: [door10]
- id: office-floor-s9-d19
  text: go through the door near the microwave, go to the lounge.
  start: {x: 23.0, y: 9.0, theta: 3.141593}
  path: [g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1, g-6_1, g-7_1, g-8_1, g-9_1, g-10_0, g-10_-1, g-10_-2, g-10_-1, g-10_0,
    g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_1, g3_2, g3_3, g3_4, g3_5, g3_6, g3_7,
    g4_8, g5_8]
  segments:
  - [0, 13]
  - [13, 36]
  landmarks: [door3, room11]
- id: office-floor-s9-d20
  text: walk towards the intersection, turn left to the stair, go through the door.
  start: {x: 6.0, y: 25.0, theta: 3.141593}
  path: [g-16_17, g-15_17, g-14_17, g-13_17, g-12_16, g-11_16, g-11_15, g-11_14, g-11_13, g-11_12, g-11_11, g-11_10, g-10_10,
    g-9_10, g-8_10, g-7_10, g-6_10, g-5_10, g-4_10, g-3_10, g-2_10, g-1_10, g0_10, g1_10, g2_10, g3_10, g3_9, g3_8, g4_7,
    g4_8, g5_8, g6_8]
  segments:
  - [0, 11]
  - [11, 28]
  - [28, 31]
  landmarks: [intersection1, stairs1, door11]
- id: office-floor-s9-d21
  text: walk to the table, go into the bathroom.
  start: {x: 26.0, y: 5.0, theta: 3.141593}
  path: [g4_-3, g4_-2, g4_-1, g4_0, g4_1, g4_2, g4_3, g4_4, g4_5, g4_6, g4_7, g4_8, g5_8, g6_7, g7_6, g6_7, g5_8, g4_8, g4_9,
    g4_10, g3_11, g3_12, g3_13, g3_14, g3_15, g2_15]
  segments:
  - [0, 14]
  - [14, 25]
  landmarks: [table2, room15]
- id: office-floor-s9-d22
  text: go through the door.
  start: {x: 30.0, y: 21.0, theta: 3.141593}
  path: [g8_13, g7_13, g6_13, g5_13, g4_13, g3_13]
  segments:
  - [0, 5]
  landmarks: [door16]
- id: office-floor-s9-d23
  text: turn right.
  start: {x: 8.0, y: 12.0, theta: 3.141593}
  path: [g-14_4, g-14_5, g-14_6, g-14_7]
  segments:
  - [0, 3]
  landmarks: [null]
- id: office-floor-s9-d24
  text: turn left, go through the door, walk to the copier, walk towards the stairs.
  start: {x: 3.0, y: 19.0, theta: -1.570796}
  path: [g-19_11, g-18_11, g-17_11, g-16_11, g-15_11, g-14_10, g-14_9, g-14_8, g-14_9, g-14_10, g-15_11, g-14_11, g-13_11,
    g-12_11, g-11_11, g-10_11, g-9_11, g-8_11, g-7_11, g-6_11, g-5_11, g-4_11, g-3_11, g-2_11, g-1_11, g0_11, g1_11, g2_11,
    g3_10, g3_9, g3_8, g4_7]
  segments:
  - [0, 4]
  - [4, 7]
  - [7, 10]
  - [10, 31]
  landmarks: [null, door8, copier1, stairs1]
