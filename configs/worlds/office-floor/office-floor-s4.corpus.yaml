world: office-floor-s4.yaml
directions:
- id: office-floor-s4-d1
  text: go to the door after the fountain, walk into the kitchen, turn left.
  start: {x: 34.0, y: 17.0, theta: -1.570796}
  path: [g28_6, g29_6, g29_7, g28_7, g27_7, g26_7, g25_7, g24_7, g23_8, g23_9, g23_10, g23_11, g22_12, g22_11, g22_10, g22_9,
    g22_8, g21_8, g20_8, g19_8, g18_8, g17_8, g16_8, g15_8, g14_8, g13_8, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g13_13,
    g13_14, g13_15, g13_16]
  segments:
  - [0, 12]
  - [12, 31]
  - [31, 35]
  landmarks: [door16, room15, null]
- id: office-floor-s4-d2
  text: walk to the desk, continue past the staircase, go through the door near the refrigerator.
  start: {x: 24.0, y: 0.0, theta: 3.141593}
  path: [g18_-11, g18_-10, g18_-9, g18_-8, g18_-7, g18_-6, g18_-5, g18_-4, g18_-3, g19_-2, g20_-1, g20_0, g19_0, g18_0, g17_0,
    g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g11_1, g11_2, g11_3, g11_4, g11_5, g11_6, g11_7, g12_8, g12_9, g12_10,
    g12_11, g12_12, g13_12, g14_12]
  segments:
  - [0, 4]
  - [4, 21]
  - [21, 35]
  landmarks: [desk4, stairs2, door15]
- id: office-floor-s4-d3
  text: head to the stair, go towards the whiteboard, turn left towards the cabinet, head to the water fountain, go through
    the door.
  start: {x: 35.0, y: 2.0, theta: 0.0}
  path: [g29_-9, g29_-8, g29_-7, g29_-6, g29_-5, g29_-4, g29_-3, g29_-2, g29_-1, g29_0, g28_0, g27_0, g26_0, g25_0, g24_0,
    g23_0, g22_0, g21_0, g20_0, g19_0, g18_0, g17_0, g16_0, g15_0, g14_0, g13_0, g14_0, g15_0, g16_0, g17_1, g16_1, g16_2,
    g16_3, g16_2, g16_1, g15_1, g14_1, g13_1, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7, g13_7, g14_7, g15_7, g16_7,
    g17_7, g18_7, g19_7, g20_7, g21_7, g22_8, g23_9, g23_10, g23_11, g22_12, g21_12, g20_12]
  segments:
  - [0, 25]
  - [25, 29]
  - [29, 32]
  - [32, 55]
  - [55, 60]
  landmarks: [stairs2, whiteboard1, cabinet9, water_fountain1, door16]
- id: office-floor-s4-d4
  text: go through the door, go straight towards the microwave, walk to the elevator, walk into the kitchen.
  start: {x: 16.0, y: 0.0, theta: 0.0}
  path: [g10_-11, g10_-10, g10_-9, g10_-8, g10_-7, g10_-6, g10_-5, g11_-4, g12_-3, g12_-2, g12_-1, g12_0, g12_1, g12_2, g12_3,
    g12_4, g12_5, g12_6, g12_7, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g14_12, g15_13, g16_14, g15_14, g14_13, g13_12,
    g12_12, g12_11, g12_10, g12_9, g12_8, g13_8, g14_7, g13_7, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12]
  segments:
  - [0, 12]
  - [12, 27]
  - [27, 37]
  - [37, 44]
  landmarks: [door3, microwave1, elevator1, room15]
- id: office-floor-s4-d5
  text: go towards the desk.
  start: {x: 33.0, y: 16.0, theta: 3.141593}
  path: [g27_5, g28_5, g29_6, g29_7, g28_7, g27_7, g26_7, g25_7, g24_8, g23_8, g23_9, g23_10, g23_11, g22_12, g21_12, g20_11,
    g19_10]
  segments:
  - [0, 16]
  landmarks: [desk11]
- id: office-floor-s4-d6
  text: go towards the door that is after the fountain, go to the tank, head to the elevator.
  start: {x: 35.0, y: 18.0, theta: 3.141593}
  path: [g29_7, g28_7, g27_7, g26_7, g25_7, g24_7, g23_8, g23_9, g23_10, g23_11, g22_12, g22_11, g22_10, g22_9, g23_8, g24_8,
    g25_7, g24_7, g23_7, g22_7, g21_7, g20_7, g19_7, g18_7, g17_7, g16_7, g15_7, g14_7]
  segments:
  - [0, 10]
  - [10, 16]
  - [16, 27]
  landmarks: [door16, tank1, elevator1]
- id: office-floor-s4-d7
  text: go through the door, turn left towards the elevator, go through the door near the phone, turn left, turn right.
  start: {x: 35.0, y: 24.0, theta: -1.570796}
  path: [g29_13, g28_13, g27_13, g26_13, g25_14, g24_15, g23_15, g22_15, g22_14, g22_13, g22_12, g22_11, g22_10, g22_9, g22_8,
    g21_8, g20_8, g19_8, g18_8, g17_8, g16_8, g15_8, g14_7, g13_7, g12_7, g12_6, g12_5, g12_4, g12_3, g12_2, g12_1, g13_1,
    g14_1, g15_1, g16_1, g16_2, g16_3, g15_3, g14_3, g13_3, g13_4, g13_5]
  segments:
  - [0, 7]
  - [7, 22]
  - [22, 36]
  - [36, 39]
  - [39, 41]
  landmarks: [door17, elevator1, door10, null, null]
- id: office-floor-s4-d8
  text: walk past the trash, head to the desk, turn left, go through the door, head to the cabinet.
  start: {x: 1.0, y: 1.0, theta: 3.141593}
  path: [g-5_-10, g-5_-9, g-5_-8, g-4_-7, g-3_-6, g-2_-5, g-1_-4, g0_-3, g1_-2, g2_-2, g2_-1, g2_0, g1_0, g0_0, g-1_0, g-2_0,
    g-3_0, g-4_0, g-5_0, g-6_0, g-5_1, g-5_2, g-5_3, g-4_4, g-5_5, g-6_6, g-6_5, g-6_4, g-6_3, g-5_2, g-5_1, g-5_0, g-5_1,
    g-5_2, g-6_3]
  segments:
  - [0, 19]
  - [19, 23]
  - [23, 25]
  - [25, 31]
  - [31, 34]
  landmarks: [trash_can3, desk6, null, door7, cabinet6]
- id: office-floor-s4-d9
  text: continue past the trash can, walk to the cabinet.
  start: {x: 0.0, y: 8.0, theta: 1.570796}
  path: [g-6_-3, g-5_-3, g-4_-3, g-3_-3, g-2_-3, g-1_-3, g0_-3, g1_-2, g2_-2, g2_-1, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-3_0,
    g-4_0, g-5_0, g-6_0, g-5_1, g-5_2, g-6_3]
  segments:
  - [0, 18]
  - [18, 21]
  landmarks: [trash_can3, cabinet6]
- id: office-floor-s4-d10
  text: go through the door, go to the kitchen.
  start: {x: 18.0, y: 3.0, theta: 0.0}
  path: [g12_-8, g12_-7, g12_-6, g12_-5, g12_-4, g12_-3, g12_-2, g12_-1, g12_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6,
    g12_7, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12]
  segments:
  - [0, 9]
  - [9, 21]
  landmarks: [door3, room15]
- id: office-floor-s4-d11
  text: walk to the elevator, head to the door after the fountain.
  start: {x: 35.0, y: 25.0, theta: -1.570796}
  path: [g29_14, g28_14, g27_14, g26_14, g25_14, g24_15, g23_15, g23_14, g22_13, g22_12, g22_11, g22_10, g22_9, g22_8, g21_8,
    g20_8, g19_7, g18_7, g17_7, g16_7, g15_7, g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_8, g23_9, g23_10,
    g23_11, g22_12]
  segments:
  - [0, 21]
  - [21, 33]
  landmarks: [elevator1, door16]
- id: office-floor-s4-d12
  text: go through the door, turn right to the water fountain, walk to the door after the tank.
  start: {x: 20.0, y: 16.0, theta: 3.141593}
  path: [g14_5, g14_4, g15_3, g16_2, g16_1, g16_0, g15_0, g14_0, g13_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7, g13_7,
    g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_8, g23_9, g23_8, g24_8, g25_7, g26_7, g27_7, g28_7, g29_7]
  segments:
  - [0, 5]
  - [5, 26]
  - [26, 33]
  landmarks: [door10, water_fountain1, door12]
- id: office-floor-s4-d13
  text: go through the door.
  start: {x: 3.0, y: 7.0, theta: 1.570796}
  path: [g-3_-4, g-2_-4, g-1_-4, g0_-3, g1_-2, g2_-2, g3_-2]
  segments:
  - [0, 6]
  landmarks: [door1]
- id: office-floor-s4-d14
  text: go through the door, go to the desk, go to the elevator.
  start: {x: 33.0, y: 4.0, theta: -1.570796}
  path: [g27_-7, g27_-6, g27_-5, g27_-4, g27_-3, g28_-2, g29_-1, g29_0, g29_1, g28_1, g27_1, g26_1, g25_1, g24_0, g24_-1,
    g23_-2, g24_-1, g24_0, g23_0, g22_0, g21_0, g20_0, g19_0, g18_1, g17_1, g16_1, g15_1, g14_1, g13_1, g12_1, g12_2, g12_3,
    g12_4, g12_5, g12_6, g12_7, g13_7, g14_7]
  segments:
  - [0, 8]
  - [8, 15]
  - [15, 37]
  landmarks: [door6, desk5, elevator1]
- id: office-floor-s4-d15
  text: go through the door, go to the lounge, walk to the door after the phone.
  start: {x: 31.0, y: 3.0, theta: -1.570796}
  path: [g25_-8, g25_-7, g25_-6, g25_-5, g25_-4, g25_-3, g25_-2, g24_-1, g24_0, g24_1, g25_1, g26_1, g27_1, g28_1, g29_0,
    g29_-1, g29_0, g28_0, g27_0, g26_0, g25_0, g24_0, g23_0, g22_0, g21_0, g20_0, g19_0, g18_0, g17_0, g16_0, g15_0, g14_0,
    g13_0, g12_0]
  segments:
  - [0, 9]
  - [9, 15]
  - [15, 33]
  landmarks: [door5, room6, door3]
- id: office-floor-s4-d16
  text: go through the door, turn left to the fridge, go through the door.
  start: {x: 4.0, y: 17.0, theta: 0.0}
  path: [g-2_6, g-2_5, g-1_4, g0_3, g1_2, g1_1, g1_0, g2_0, g3_0, g4_0, g5_0, g6_0, g7_0, g8_0, g9_0, g10_0, g11_1, g11_2,
    g11_3, g11_4, g11_5, g11_6, g11_7, g11_8, g11_9, g11_10, g11_11, g12_12, g13_12, g14_12, g15_12, g14_12, g13_12, g12_12,
    g11_12]
  segments:
  - [0, 6]
  - [6, 30]
  - [30, 34]
  landmarks: [door8, refrigerator1, door15]
- id: office-floor-s4-d17
  text: turn left, walk to the elevator.
  start: {x: 24.0, y: 12.0, theta: -1.570796}
  path: [g18_1, g19_1, g20_1, g19_1, g18_1, g17_1, g16_1, g15_1, g14_1, g13_1, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7,
    g13_7, g14_7]
  segments:
  - [0, 2]
  - [2, 18]
  landmarks: [null, elevator1]
- id: office-floor-s4-d18
  text: turn right, walk to the tank, go through the door, walk towards the desk.
  start: {x: 19.0, y: 10.0, theta: 0.0}
  path: [g13_-1, g13_-2, g13_-3, g13_-4, g13_-3, g13_-2, g12_-1, g12_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7, g13_7,
    g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_7, g23_7, g24_7, g25_7, g26_7, g27_7, g28_7, g29_7, g29_6,
    g29_5, g29_6, g29_7, g28_7, g27_7, g26_7, g25_7, g24_7, g23_8, g23_9, g23_10, g23_11, g22_12, g21_12, g20_11, g19_10]
  segments:
  - [0, 3]
  - [3, 27]
  - [27, 33]
  - [33, 48]
  landmarks: [null, tank1, door12, desk11]
- id: office-floor-s4-d19
  text: walk past the elevator, walk to the door after the tank, walk into the kitchen, go to the bathroom.
  start: {x: 8.0, y: 14.0, theta: 1.570796}
  path: [g2_3, g1_2, g1_1, g2_1, g3_1, g4_1, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1, g11_2, g11_3, g11_4, g11_5, g11_6,
    g12_7, g13_7, g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_7, g23_7, g24_7, g25_7, g26_7, g27_7, g28_7,
    g29_7, g28_7, g27_7, g26_7, g25_7, g24_7, g23_7, g22_7, g21_7, g20_7, g19_7, g18_7, g17_7, g16_7, g15_7, g14_7, g13_7,
    g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g12_12, g12_11, g12_10, g12_9, g11_8, g10_8, g9_8, g8_8, g8_9]
  segments:
  - [0, 23]
  - [23, 35]
  - [35, 57]
  - [57, 66]
  landmarks: [elevator1, door12, room15, room14]
- id: office-floor-s4-d20
  text: go to the table, walk towards the cabinets, walk towards the whiteboard.
  start: {x: 34.0, y: 27.0, theta: 3.141593}
  path: [g28_16, g28_15, g28_14, g27_13, g26_12, g25_11, g25_12, g25_13, g25_14, g24_15, g23_15, g23_14, g23_13, g22_12, g21_12,
    g20_12, g19_12, g18_12, g17_12, g18_12, g19_12, g20_12, g21_12, g22_12, g22_13, g22_14, g23_15, g24_15, g25_15, g26_14,
    g27_13, g28_12]
  segments:
  - [0, 5]
  - [5, 18]
  - [18, 31]
  landmarks: [table4, cabinet11, whiteboard4]
- id: office-floor-s4-d21
  text: go towards the intersection, go towards the staircase, walk to the elevator.
  start: {x: 29.0, y: 25.0, theta: -1.570796}
  path: [g23_14, g23_13, g23_12, g23_11, g23_10, g23_9, g23_8, g22_7, g21_7, g20_7, g19_7, g18_7, g17_7, g16_7, g15_7, g14_7,
    g13_7, g12_7, g12_6, g12_5, g12_4, g12_3, g12_2, g12_1, g13_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7, g13_7,
    g14_7]
  segments:
  - [0, 7]
  - [7, 24]
  - [24, 33]
  landmarks: [intersection6, stairs2, elevator1]
- id: office-floor-s4-d22
  text: turn right to the stairs, go towards the elevator, go to the phone, go through the door.
  start: {x: 22.0, y: 24.0, theta: -1.570796}
  path: [g16_13, g15_13, g14_13, g13_12, g12_12, g12_11, g12_10, g12_9, g12_8, g12_7, g12_6, g12_5, g12_4, g12_3, g12_2, g12_1,
    g13_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7, g13_7, g14_7, g13_7, g12_7, g12_6, g12_5, g12_4, g12_3, g12_2,
    g12_1, g13_1, g14_1, g15_1, g16_0, g16_1, g16_2, g16_3]
  segments:
  - [0, 16]
  - [16, 25]
  - [25, 37]
  - [37, 40]
  landmarks: [stairs2, elevator1, phone1, door10]
- id: office-floor-s4-d23
  text: walk to the door that is after the fountain.
  start: {x: 25.0, y: 19.0, theta: 3.141593}
  path: [g19_8, g20_8, g21_8, g22_8, g23_9, g23_10, g23_11, g22_12]
  segments:
  - [0, 7]
  landmarks: [door16]
- id: office-floor-s4-d24
  text: go through the door, head to the table, go through the door.
  start: {x: 22.0, y: 2.0, theta: -1.570796}
  path: [g16_-9, g16_-8, g16_-7, g16_-6, g15_-5, g14_-4, g13_-3, g13_-2, g12_-1, g12_0, g12_1, g12_2, g12_3, g12_4, g12_5,
    g12_6, g12_7, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g13_11, g13_10, g13_9, g13_10, g13_11, g13_12, g12_12, g11_12]
  segments:
  - [0, 10]
  - [10, 25]
  - [25, 30]
  landmarks: [door3, table3, door15]
