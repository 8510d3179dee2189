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
  text: walk to the desk, continue past the staircase, walk towards the phone.
  start: {x: 24.0, y: 0.0, theta: 3.141593}
  path: [g18_-11, g18_-10, g18_-9, g18_-8, g18_-7, g18_-6, g18_-5, g18_-4, g18_-3, g19_-2, g20_-1, g20_0, g19_0, g18_0, g17_0,
    g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0, g16_0]
  segments:
  - [0, 4]
  - [4, 21]
  - [21, 27]
  landmarks: [desk4, stairs2, phone1]
- id: office-floor-s4-d3
  text: walk towards the desk, go to the door after the fountain.
  start: {x: 33.0, y: 25.0, theta: 0.0}
  path: [g27_14, g26_14, g25_14, g24_15, g23_15, g23_14, g23_13, g22_12, g21_12, g20_11, g19_10, g20_11, g21_12, g22_12, g22_11,
    g22_10, g23_9, g23_8, g24_8, g25_8, g26_8, g27_8, g28_8, g29_7]
  segments:
  - [0, 10]
  - [10, 23]
  landmarks: [desk11, door12]
- id: office-floor-s4-d4
  text: turn right, go through the door, walk past the table, turn right, turn right.
  start: {x: 35.0, y: 2.0, theta: 0.0}
  path: [g29_-9, g29_-10, g29_-11, g29_-10, g29_-9, g29_-8, g29_-7, g29_-6, g29_-5, g29_-4, g29_-3, g29_-2, g29_-1, g29_0,
    g29_1, g29_0, g29_-1, g29_-2, g29_-3, g29_-4, g29_-5, g29_-6, g29_-7, g29_-8, g29_-9, g29_-10, g29_-11, g28_-11, g27_-11,
    g27_-10, g27_-9]
  segments:
  - [0, 2]
  - [2, 14]
  - [14, 26]
  - [26, 28]
  - [28, 30]
  landmarks: [null, door6, table1, null, null]
- id: office-floor-s4-d5
  text: turn left to the stairs, turn right to the tank, walk to the elevator.
  start: {x: 31.0, y: 5.0, theta: 0.0}
  path: [g25_-6, g25_-5, g25_-4, g25_-3, g25_-2, g24_-1, g24_0, g23_0, g22_0, g21_0, g20_0, g19_0, g18_0, g17_0, g16_0, g15_0,
    g14_0, g13_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7, g13_7, g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7,
    g21_7, g22_7, g23_7, g24_7, g25_7, g24_7, g23_7, g22_7, g21_7, g20_7, g19_7, g18_7, g17_7, g16_7, g15_7, g14_7]
  segments:
  - [0, 17]
  - [17, 37]
  - [37, 48]
  landmarks: [stairs2, tank1, elevator1]
- id: office-floor-s4-d6
  text: turn right, continue past the phone, go through the door, turn right.
  start: {x: 24.0, y: 2.0, theta: 3.141593}
  path: [g18_-9, g18_-8, g18_-7, g18_-6, g18_-5, g18_-4, g18_-3, g19_-2, g20_-1, g20_0, g19_0, g18_0, g17_0, g16_0, g15_0,
    g14_0, g13_0, g12_0, g12_-1, g12_-2, g11_-2, g10_-2]
  segments:
  - [0, 2]
  - [2, 16]
  - [16, 19]
  - [19, 21]
  landmarks: [null, phone1, door3, null]
- id: office-floor-s4-d7
  text: go towards the door that is after the fountain, go to the tank, head to the elevator.
  start: {x: 31.0, y: 15.0, theta: 3.141593}
  path: [g25_4, g26_4, g27_4, g28_5, g29_6, g29_7, g28_8, g27_8, g26_8, g25_8, g24_8, g23_8, g23_9, g23_10, g23_11, g22_12,
    g22_11, g22_10, g22_9, g23_8, g24_8, g25_7, g24_7, g23_7, g22_7, g21_7, g20_7, g19_7, g18_7, g17_7, g16_7, g15_7, g14_7]
  segments:
  - [0, 15]
  - [15, 21]
  - [21, 32]
  landmarks: [door16, tank1, elevator1]
- id: office-floor-s4-d8
  text: go through the door, go towards the whiteboard, turn left, go towards the table, turn left.
  start: {x: 35.0, y: 24.0, theta: -1.570796}
  path: [g29_13, g28_13, g27_13, g26_13, g25_14, g24_15, g23_15, g22_15, g23_15, g24_15, g25_15, g26_14, g27_13, g28_12, g29_13,
    g30_14, g29_14, g28_14, g27_13, g26_12, g25_11, g26_10, g27_9]
  segments:
  - [0, 7]
  - [7, 13]
  - [13, 15]
  - [15, 20]
  - [20, 22]
  landmarks: [door17, whiteboard4, null, table4, null]
- id: office-floor-s4-d9
  text: walk to the whiteboard, go through the door, go to the fountain, go through the door, walk towards the intersection.
  start: {x: 22.0, y: 14.0, theta: 1.570796}
  path: [g16_3, g16_2, g16_1, g17_1, g16_1, g16_2, g16_3, g16_2, g16_1, g15_1, g14_1, g13_1, g12_1, g12_2, g12_3, g12_4, g12_5,
    g12_6, g12_7, g13_7, g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_8, g23_9, g23_10, g23_11, g22_12, g21_12,
    g20_12, g21_12, g22_12, g22_11, g22_10, g22_9, g22_8, g22_7]
  segments:
  - [0, 3]
  - [3, 6]
  - [6, 29]
  - [29, 34]
  - [34, 41]
  landmarks: [whiteboard1, door10, water_fountain1, door16, intersection6]
- id: office-floor-s4-d10
  text: go through the door, turn left to the desk, go through the door, go to the elevator, go through the door near the
    refrigerator.
  start: {x: 36.0, y: 15.0, theta: 3.141593}
  path: [g30_4, g30_5, g29_6, g29_7, g29_8, g28_8, g27_8, g26_8, g25_8, g24_8, g23_8, g23_9, g23_10, g23_11, g22_12, g21_12,
    g20_11, g19_10, g20_11, g21_12, g22_12, g23_12, g23_11, g23_10, g23_9, g22_8, g21_8, g20_8, g19_8, g18_7, g17_7, g16_7,
    g15_7, g14_7, g13_7, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g14_12]
  segments:
  - [0, 4]
  - [4, 17]
  - [17, 21]
  - [21, 33]
  - [33, 41]
  landmarks: [door12, desk11, door16, elevator1, door15]
- id: office-floor-s4-d11
  text: walk past the phone, walk to the fridge, go through the door.
  start: {x: 15.0, y: 16.0, theta: -1.570796}
  path: [g9_5, g9_4, g9_3, g8_2, g8_1, g9_1, g10_1, g11_1, g12_0, g13_0, g14_0, g15_0, g16_0, g17_0, g18_0, g19_0, g18_0,
    g17_0, g16_0, g15_0, g14_0, g13_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6, g12_7, g12_8, g12_9, g12_10, g12_11, g12_12,
    g13_12, g14_12, g15_12, g14_12, g13_12, g12_12, g11_12]
  segments:
  - [0, 15]
  - [15, 36]
  - [36, 40]
  landmarks: [phone1, refrigerator1, door15]
- id: office-floor-s4-d12
  text: go through the door, go into the kitchen, turn left, turn right, walk towards the elevator.
  start: {x: 21.0, y: 2.0, theta: 1.570796}
  path: [g15_-9, g15_-8, g15_-7, g15_-6, g14_-5, g13_-4, g12_-3, g12_-2, g12_-1, g12_0, g12_1, g12_2, g12_3, g12_4, g12_5,
    g12_6, g12_7, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g13_13, g13_14, g13_15, g13_16, g14_16, g15_16, g16_16, g16_15,
    g15_14, g14_13, g13_12, g12_12, g12_11, g12_10, g12_9, g12_8, g13_8, g14_7]
  segments:
  - [0, 10]
  - [10, 22]
  - [22, 26]
  - [26, 29]
  - [29, 40]
  landmarks: [door3, room15, null, null, elevator1]
- id: office-floor-s4-d13
  text: go through the door, walk to the door that is after the tank, head to the door that is after the fountain, walk towards
    the elevator, go to the phone.
  start: {x: 21.0, y: 1.0, theta: 0.0}
  path: [g15_-10, g15_-9, g15_-8, g15_-7, g14_-6, g13_-5, g12_-4, g12_-3, g12_-2, g12_-1, g12_0, g12_1, g12_2, g12_3, g12_4,
    g12_5, g12_6, g12_7, g13_7, g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_7, g23_7, g24_7, g25_7, g26_7,
    g27_7, g28_7, g29_7, g28_7, g27_7, g26_7, g25_7, g24_7, g23_8, g23_9, g23_10, g23_11, g22_12, g22_11, g22_10, g22_9, g22_8,
    g21_8, g20_8, g19_8, g18_8, g17_8, g16_8, g15_8, g14_7, g13_7, g12_7, g12_6, g12_5, g12_4, g12_3, g12_2, g12_1, g13_1,
    g14_1, g15_1, g16_0]
  segments:
  - [0, 11]
  - [11, 34]
  - [34, 44]
  - [44, 56]
  - [56, 68]
  landmarks: [door3, door12, door16, elevator1, phone1]
- id: office-floor-s4-d14
  text: go through the door near the fridge, turn left.
  start: {x: 24.0, y: 18.0, theta: 0.0}
  path: [g18_7, g17_7, g16_7, g15_7, g14_7, g13_7, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g14_12, g14_13, g14_14, g14_15]
  segments:
  - [0, 12]
  - [12, 15]
  landmarks: [door15, null]
- id: office-floor-s4-d15
  text: go straight towards the desk, turn right, walk towards the elevator, continue past the tank, walk towards the cabinets.
  start: {x: 12.0, y: 17.0, theta: 0.0}
  path: [g6_6, g7_6, g8_6, g9_5, g8_4, g7_3, g8_2, g8_1, g9_1, g10_1, g11_1, g11_2, g11_3, g12_4, g12_5, g12_6, g12_7, g13_7,
    g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_7, g23_7, g24_7, g25_7, g26_7, g27_7, g28_7, g27_7, g26_7,
    g25_7, g24_7, g23_8, g23_9, g23_10, g22_11, g22_12, g21_12, g20_12, g19_12, g18_12, g17_12]
  segments:
  - [0, 3]
  - [3, 5]
  - [5, 18]
  - [18, 32]
  - [32, 46]
  landmarks: [desk8, null, elevator1, tank1, cabinet11]
- id: office-floor-s4-d16
  text: turn right.
  start: {x: 0.0, y: 24.0, theta: 0.0}
  path: [g-6_13, g-6_12, g-6_11, g-6_10, g-6_9]
  segments:
  - [0, 4]
  landmarks: [null]
- id: office-floor-s4-d17
  text: turn right, turn left towards the staircase, go to the phone.
  start: {x: 25.0, y: 0.0, theta: 1.570796}
  path: [g19_-11, g20_-11, g21_-11, g22_-11, g22_-10, g22_-9, g22_-8, g22_-7, g22_-6, g22_-5, g21_-4, g20_-3, g20_-2, g20_-1,
    g20_0, g19_0, g18_0, g17_0, g16_0, g15_0, g14_0, g13_0, g14_0, g15_0, g16_0]
  segments:
  - [0, 3]
  - [3, 21]
  - [21, 24]
  landmarks: [null, stairs2, phone1]
- id: office-floor-s4-d18
  text: go to the door that is after the fountain, head to the intersection.
  start: {x: 20.0, y: 18.0, theta: 1.570796}
  path: [g14_7, g15_7, g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_8, g23_9, g23_10, g23_11, g22_12, g22_11, g22_10, g22_9,
    g22_8, g22_7]
  segments:
  - [0, 12]
  - [12, 17]
  landmarks: [door16, intersection6]
- id: office-floor-s4-d19
  text: turn left to the elevator.
  start: {x: 16.0, y: 3.0, theta: 0.0}
  path: [g10_-8, g10_-7, g10_-6, g10_-5, g10_-4, g10_-3, g11_-2, g12_-1, g12_0, g12_1, g12_2, g12_3, g12_4, g12_5, g12_6,
    g12_7, g13_7, g14_7]
  segments:
  - [0, 17]
  landmarks: [elevator1]
- id: office-floor-s4-d20
  text: go through the door, walk towards the staircase, go into the bathroom, turn left.
  start: {x: 5.0, y: 12.0, theta: 0.0}
  path: [g-1_1, g0_1, g1_1, g1_2, g1_3, g1_2, g1_1, g0_1, g1_1, g2_1, g3_1, g4_1, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1,
    g11_2, g11_3, g11_4, g11_5, g11_6, g11_7, g10_7, g9_7, g8_8, g8_9, g7_9, g6_9]
  segments:
  - [0, 4]
  - [4, 7]
  - [7, 28]
  - [28, 30]
  landmarks: [door8, stairs1, room14, null]
- id: office-floor-s4-d21
  text: turn right towards the cabinets, walk to the intersection.
  start: {x: 4.0, y: 14.0, theta: 1.570796}
  path: [g-2_3, g-1_3, g0_3, g1_4, g2_5, g3_6, g3_5, g3_4, g2_3, g1_2, g1_1, g2_0]
  segments:
  - [0, 5]
  - [5, 11]
  landmarks: [cabinet7, intersection1]
- id: office-floor-s4-d22
  text: go to the bathroom, walk to the elevator, walk towards the tank.
  start: {x: 21.0, y: 18.0, theta: 1.570796}
  path: [g15_7, g14_7, g13_7, g12_7, g11_7, g10_7, g9_7, g8_8, g8_9, g8_8, g9_8, g10_8, g11_8, g12_8, g13_8, g14_7, g15_7,
    g16_7, g17_7, g18_7, g19_7, g20_7, g21_7, g22_7, g23_7, g24_7, g25_7]
  segments:
  - [0, 8]
  - [8, 15]
  - [15, 26]
  landmarks: [room14, elevator1, tank1]
- id: office-floor-s4-d23
  text: walk to the phone, turn right, turn left.
  start: {x: 32.0, y: 7.0, theta: -1.570796}
  path: [g26_-4, g26_-3, g25_-2, g24_-1, g24_0, g23_0, g22_0, g21_0, g20_0, g19_0, g18_0, g17_0, g16_0, g16_1, g16_2, g16_3,
    g15_3, g14_3, g13_3]
  segments:
  - [0, 12]
  - [12, 15]
  - [15, 18]
  landmarks: [phone1, null, null]
- id: office-floor-s4-d24
  text: go towards the water fountain, walk to the table, go through the door, turn left, walk towards the fridge.
  start: {x: 25.0, y: 19.0, theta: 3.141593}
  path: [g19_8, g20_8, g21_8, g22_8, g23_9, g23_10, g23_11, g23_12, g23_13, g23_14, g23_15, g24_15, g24_14, g24_13, g24_12,
    g25_11, g25_12, g25_13, g25_14, g24_15, g23_15, g22_15, g22_14, g22_13, g22_12, g22_11, g22_10, g22_9, g22_8, g21_8, g20_8,
    g19_8, g18_8, g17_8, g16_8, g15_8, g14_8, g13_8, g12_8, g12_9, g12_10, g12_11, g12_12, g13_12, g14_12, g15_12]
  segments:
  - [0, 4]
  - [4, 15]
  - [15, 21]
  - [21, 25]
  - [25, 45]
  landmarks: [water_fountain1, table4, door17, null, refrigerator1]
