world: office-floor-s9.yaml
directions:
- id: office-floor-s9-d1
  text: walk past the staircase, walk towards the door that is after the staircase.
  start: {x: 20.0, y: 8.0, theta: 3.141593}
  path: [g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_1, g3_2, g3_3, g4_4, g4_5, g4_6, g4_7, g4_8, g4_9, g4_10, g4_9, g4_8, g4_7, g4_6,
    g3_5]
  segments:
  - [0, 14]
  - [14, 19]
  landmarks: [stairs1, door10]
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
  text: walk towards the door that is after the staircase, head to the water fountain, go to the table, go past the stair,
    turn right towards the desk.
  start: {x: 26.0, y: 22.0, theta: -1.570796}
  path: [g4_14, g4_13, g4_12, g4_11, g4_10, g4_9, g4_8, g4_7, g4_6, g3_5, g3_4, g3_3, g3_2, g4_1, g5_1, g6_1, g7_0, g6_0,
    g5_0, g4_1, g4_2, g4_3, g4_4, g4_5, g4_6, g4_7, g4_8, g5_8, g6_7, g7_6, g6_7, g5_8, g4_8, g4_7, g4_6, g4_5, g4_4, g3_5,
    g2_5, g1_5, g0_5, g-1_6, g-2_7]
  segments:
  - [0, 9]
  - [9, 16]
  - [16, 29]
  - [29, 36]
  - [36, 42]
  landmarks: [door10, water_fountain1, table2, stairs1, desk8]
- id: office-floor-s9-d5
  text: turn right, go into the kitchen, go towards the trash, walk into the copy room.
  start: {x: 21.0, y: 10.0, theta: 1.570796}
  path: [g-1_2, g0_2, g1_2, g2_2, g2_3, g2_4, g2_5, g3_5, g3_4, g3_3, g3_2, g3_1, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_1,
    g-5_1, g-6_1, g-7_1, g-8_1, g-9_1, g-10_0, g-10_-1, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0,
    g0_0, g1_0, g2_0, g3_1, g3_2, g3_3, g3_4, g4_5, g4_6, g4_7, g4_8, g4_9, g3_10, g2_10, g1_10, g0_10, g-1_10, g-2_10, g-3_10,
    g-4_10, g-5_10, g-6_10, g-7_10, g-8_10, g-8_9]
  segments:
  - [0, 3]
  - [3, 25]
  - [25, 43]
  - [43, 60]
  landmarks: [null, room3, trash_can1, room9]
- id: office-floor-s9-d6
  text: go to the lounge, go towards the microwave, head to the elevator, walk to the trash can.
  start: {x: 32.0, y: 23.0, theta: 3.141593}
  path: [g10_15, g9_15, g8_15, g7_15, g6_14, g5_13, g4_13, g4_12, g4_11, g4_10, g4_9, g4_8, g5_8, g4_8, g4_7, g4_6, g4_5,
    g4_4, g4_3, g4_2, g3_1, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1, g-6_1, g-7_1, g-8_1, g-9_1, g-10_0, g-10_-1,
    g-11_-2, g-10_-1, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_1, g3_2,
    g3_3, g4_4, g4_5]
  segments:
  - [0, 12]
  - [12, 35]
  - [35, 45]
  - [45, 54]
  landmarks: [room11, microwave1, elevator1, trash_can1]
- id: office-floor-s9-d7
  text: head to the stairs, go into the kitchen, walk towards the refrigerator.
  start: {x: 5.0, y: 18.0, theta: -1.570796}
  path: [g-17_10, g-16_10, g-15_10, g-14_10, g-13_10, g-12_10, g-11_10, g-10_10, g-9_10, g-8_10, g-7_10, g-6_10, g-5_10, g-4_10,
    g-3_10, g-2_10, g-1_10, g0_10, g1_10, g2_10, g3_10, g3_9, g3_8, g4_7, g4_6, g4_5, g4_4, g4_3, g4_2, g3_1, g2_1, g1_1,
    g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1, g-6_1, g-7_1, g-8_1, g-9_1, g-10_0, g-10_-1, g-10_-2, g-10_-3, g-10_-4, g-10_-5,
    g-11_-6, g-12_-7]
  segments:
  - [0, 23]
  - [23, 43]
  - [43, 49]
  landmarks: [stairs1, room3, refrigerator1]
- id: office-floor-s9-d8
  text: go through the door, turn right to the elevator.
  start: {x: 10.0, y: 6.0, theta: -1.570796}
  path: [g-12_-2, g-11_-2, g-10_-1, g-10_0, g-10_1, g-9_1, g-8_1, g-7_1, g-6_1, g-5_1, g-4_1, g-3_1, g-2_0]
  segments:
  - [0, 4]
  - [4, 12]
  landmarks: [door3, elevator1]
- id: office-floor-s9-d9
  text: go towards the intersection, go towards the printer, turn left, go to the lounge, head to the trashcan.
  start: {x: 1.0, y: 24.0, theta: 1.570796}
  path: [g-21_16, g-21_15, g-21_14, g-21_13, g-21_12, g-21_11, g-20_11, g-19_11, g-18_11, g-17_11, g-16_11, g-15_11, g-14_11,
    g-13_11, g-12_11, g-11_10, g-10_10, g-9_10, g-8_10, g-8_9, g-8_8, g-8_7, g-9_6, g-10_5, g-10_4, g-10_3, g-9_3, g-8_3,
    g-7_3, g-7_4, g-7_5, g-7_6, g-7_7, g-7_8, g-8_9, g-8_10, g-7_10, g-6_10, g-5_10, g-4_10, g-3_10, g-2_10, g-1_10, g0_10,
    g1_10, g2_10, g3_10, g3_9, g4_8, g5_8, g4_8, g4_7, g4_6, g4_5]
  segments:
  - [0, 15]
  - [15, 25]
  - [25, 28]
  - [28, 49]
  - [49, 53]
  landmarks: [intersection1, printer1, null, room11, trash_can1]
- id: office-floor-s9-d10
  text: go through the door, go into the kitchen, go to the lounge, go to the bathroom.
  start: {x: 0.0, y: 2.0, theta: -1.570796}
  path: [g-22_-6, g-22_-5, g-21_-4, g-20_-3, g-19_-2, g-18_-1, g-18_0, g-18_1, g-17_1, g-16_1, g-15_1, g-14_1, g-13_1, g-12_1,
    g-11_1, g-10_0, g-10_-1, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_1,
    g3_2, g3_3, g3_4, g3_5, g3_6, g3_7, g4_8, g5_8, g4_8, g4_9, g4_10, g4_11, g4_12, g4_13, g4_14, g3_15, g2_15]
  segments:
  - [0, 7]
  - [7, 16]
  - [16, 38]
  - [38, 47]
  landmarks: [door1, room3, room11, room15]
- id: office-floor-s9-d11
  text: walk to the elevator, go towards the door that is after the stair, turn right to the table.
  start: {x: 31.0, y: 3.0, theta: 1.570796}
  path: [g9_-5, g8_-5, g7_-5, g6_-5, g5_-5, g4_-5, g4_-6, g4_-5, g4_-4, g4_-3, g4_-2, g4_-1, g4_0, g4_1, g4_2, g4_3, g4_4,
    g4_5, g4_6, g4_7, g4_8, g5_8, g6_7, g7_6]
  segments:
  - [0, 6]
  - [6, 20]
  - [20, 23]
  landmarks: [elevator2, door11, table2]
- id: office-floor-s9-d12
  text: go through the door, turn right, go into the copy room.
  start: {x: 32.0, y: 23.0, theta: 0.0}
  path: [g10_15, g9_15, g8_15, g7_15, g6_14, g5_13, g4_13, g3_13, g3_14, g3_15, g3_16, g3_15, g3_14, g3_13, g3_12, g3_11,
    g2_11, g1_11, g0_11, g-1_11, g-2_11, g-3_11, g-4_11, g-5_11, g-6_11, g-7_11, g-8_10, g-8_9]
  segments:
  - [0, 7]
  - [7, 10]
  - [10, 27]
  landmarks: [door16, null, room9]
- id: office-floor-s9-d13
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
- id: office-floor-s9-d14
  text: go into the copy room, head to the stair.
  start: {x: 18.0, y: 15.0, theta: 1.570796}
  path: [g-4_7, g-3_7, g-2_7, g-1_7, g0_7, g1_6, g2_5, g3_5, g3_6, g3_7, g3_8, g3_9, g3_10, g2_10, g1_10, g0_10, g-1_10, g-2_10,
    g-3_10, g-4_10, g-5_10, g-6_10, g-7_10, g-8_10, g-8_9, g-8_10, g-7_10, g-6_10, g-5_10, g-4_10, g-3_10, g-2_10, g-1_10,
    g0_10, g1_10, g2_10, g3_10, g3_9, g3_8, g4_7]
  segments:
  - [0, 24]
  - [24, 39]
  landmarks: [room9, stairs1]
- id: office-floor-s9-d15
  text: walk towards the door after the stairs, walk past the cabinets, go to the bathroom.
  start: {x: 21.0, y: 11.0, theta: 3.141593}
  path: [g-1_3, g0_3, g1_4, g2_5, g3_5, g3_6, g4_7, g4_8, g4_7, g4_6, g3_5, g2_5, g2_6, g2_7, g2_8, g2_7, g2_6, g2_5, g3_5,
    g3_6, g3_7, g3_8, g3_9, g3_10, g3_11, g3_12, g3_13, g3_14, g3_15, g2_15]
  segments:
  - [0, 7]
  - [7, 14]
  - [14, 29]
  landmarks: [door11, cabinet10, room15]
- id: office-floor-s9-d16
  text: go straight towards the printer, go through the door, go to the bathroom.
  start: {x: 4.0, y: 25.0, theta: 0.0}
  path: [g-18_17, g-17_17, g-16_17, g-15_17, g-14_17, g-13_17, g-12_16, g-11_16, g-10_15, g-10_14, g-10_13, g-10_12, g-10_11,
    g-9_11, g-8_10, g-8_9, g-8_8, g-8_7, g-8_6, g-8_5, g-9_4, g-10_3, g-10_4, g-10_5, g-10_6, g-10_7, g-9_8, g-8_9, g-8_10,
    g-8_11, g-7_11, g-6_11, g-5_11, g-4_11, g-3_11, g-2_11, g-1_11, g0_11, g1_11, g2_11, g3_11, g3_12, g3_13, g3_14, g3_15,
    g2_15]
  segments:
  - [0, 21]
  - [21, 29]
  - [29, 45]
  landmarks: [printer1, door9, room15]
- id: office-floor-s9-d17
  text: go through the door, walk to the table, walk towards the elevator.
  start: {x: 13.0, y: 1.0, theta: 3.141593}
  path: [g-9_-7, g-9_-6, g-9_-5, g-9_-4, g-9_-3, g-9_-2, g-10_-1, g-10_0, g-10_1, g-10_0, g-10_-1, g-10_-2, g-10_-3, g-10_-4,
    g-10_-5, g-10_-6, g-10_-7, g-10_-6, g-10_-5, g-10_-4, g-10_-3, g-10_-2, g-10_-1, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0,
    g-4_0, g-3_0, g-2_0]
  segments:
  - [0, 8]
  - [8, 16]
  - [16, 31]
  landmarks: [door3, table1, elevator1]
- id: office-floor-s9-d18
  text: turn right, turn right towards the cabinet, head to the desk, walk to the printer, go through the door.
  start: {x: 4.0, y: 13.0, theta: 0.0}
  path: [g-18_5, g-18_4, g-18_3, g-18_2, g-19_2, g-20_3, g-21_4, g-22_5, g-21_5, g-20_5, g-19_5, g-18_5, g-17_4, g-16_3, g-16_4,
    g-16_5, g-16_6, g-16_7, g-16_8, g-17_9, g-17_10, g-16_10, g-15_10, g-14_10, g-13_10, g-12_10, g-11_10, g-10_10, g-9_10,
    g-8_10, g-8_9, g-8_8, g-8_7, g-8_6, g-8_5, g-9_4, g-10_3, g-10_4, g-10_5, g-10_6, g-10_7, g-9_8, g-8_9, g-8_10, g-8_11]
  segments:
  - [0, 3]
  - [3, 7]
  - [7, 13]
  - [13, 36]
  - [36, 44]
  landmarks: [null, cabinet8, desk6, printer1, door9]
- id: office-floor-s9-d19
  text: walk to the microwave, go through the door, turn right.
  start: {x: 0.0, y: 6.0, theta: 1.570796}
  path: [g-22_-2, g-21_-2, g-20_-2, g-19_-2, g-18_-1, g-18_0, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0,
    g-10_-1, g-11_-2, g-10_-1, g-10_0, g-10_1, g-9_1, g-8_1, g-7_1]
  segments:
  - [0, 15]
  - [15, 18]
  - [18, 21]
  landmarks: [microwave1, door3, null]
- id: office-floor-s9-d20
  text: go towards the intersection, go through the door near the stairs.
  start: {x: 3.0, y: 26.0, theta: -1.570796}
  path: [g-19_18, g-19_17, g-19_16, g-19_15, g-19_14, g-20_13, g-21_12, g-21_11, g-20_11, g-19_11, g-18_11, g-17_11, g-16_11,
    g-15_11, g-14_11, g-13_11, g-12_10, g-11_10, g-10_10, g-9_10, g-8_10, g-7_10, g-6_10, g-5_10, g-4_10, g-3_10, g-2_10,
    g-1_10, g0_10, g1_10, g2_10, g3_10, g3_9, g4_8, g5_8, g6_8]
  segments:
  - [0, 17]
  - [17, 35]
  landmarks: [intersection1, door11]
- id: office-floor-s9-d21
  text: turn right, go to the copy room, go towards the whiteboard.
  start: {x: 10.0, y: 12.0, theta: 3.141593}
  path: [g-12_4, g-12_5, g-12_6, g-12_7, g-13_8, g-14_9, g-14_10, g-13_10, g-12_10, g-11_10, g-10_10, g-9_10, g-8_10, g-8_9,
    g-8_10, g-9_10, g-10_11, g-10_12, g-10_13, g-10_14, g-10_15, g-10_16, g-9_16, g-9_15, g-9_14, g-9_13, g-8_12]
  segments:
  - [0, 2]
  - [2, 13]
  - [13, 26]
  landmarks: [null, room9, whiteboard4]
- id: office-floor-s9-d22
  text: go through the door, turn right.
  start: {x: 5.0, y: 14.0, theta: -1.570796}
  path: [g-17_6, g-17_7, g-17_8, g-17_9, g-17_10, g-17_11, g-16_11, g-15_11, g-14_11]
  segments:
  - [0, 5]
  - [5, 8]
  landmarks: [door7, null]
- id: office-floor-s9-d23
  text: go towards the trash.
  start: {x: 16.0, y: 3.0, theta: 3.141593}
  path: [g-6_-5, g-6_-4, g-5_-3, g-4_-2, g-3_-1, g-3_0, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_1, g3_2, g3_3, g3_4, g4_5]
  segments:
  - [0, 15]
  landmarks: [trash_can1]
- id: office-floor-s9-d24
  text: go through the door near the stairs, go past the stair.
  start: {x: 33.0, y: 0.0, theta: 1.570796}
  path: [g11_-8, g10_-8, g9_-8, g8_-8, g7_-7, g6_-6, g5_-5, g4_-5, g4_-4, g4_-3, g4_-2, g4_-1, g4_0, g4_1, g4_2, g4_3, g4_4,
    g4_5, g4_6, g4_7, g4_8, g5_8, g6_8, g5_8, g4_8, g4_7, g4_6, g4_5]
  segments:
  - [0, 22]
  - [22, 27]
  landmarks: [door11, stairs1]
