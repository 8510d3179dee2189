world: office-floor-s5.yaml
directions:
- id: office-floor-s5-d1
  text: turn left, turn left, go towards the tank, walk to the phone.
  start: {x: 1.0, y: 19.0, theta: -1.570796}
  path: [g-32_5, g-31_5, g-30_5, g-29_5, g-29_6, g-29_7, g-29_8, g-29_9, g-28_8, g-27_7, g-26_7, g-26_6, g-26_5, g-25_4, g-25_3,
    g-25_2, g-25_1, g-25_0, g-24_0, g-23_0, g-22_0, g-21_0, g-20_0, g-19_0, g-18_0, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0,
    g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-7_-2, g-7_-3, g-7_-4, g-7_-5, g-7_-6, g-7_-7, g-7_-8, g-7_-9, g-7_-10,
    g-7_-11, g-6_-12]
  segments:
  - [0, 3]
  - [3, 7]
  - [7, 30]
  - [30, 46]
  landmarks: [null, null, tank1, phone1]
- id: office-floor-s5-d2
  text: go straight to the elevator, go to the tank.
  start: {x: 32.0, y: 21.0, theta: -1.570796}
  path: [g-1_7, g-1_6, g-1_5, g-1_4, g-1_3, g-1_2, g-2_1, g-2_0, g-1_-1, g0_-1, g1_-1, g2_-1, g3_-1, g2_-1, g1_-1, g0_-1,
    g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1, g-12_-1]
  segments:
  - [0, 12]
  - [12, 27]
  landmarks: [elevator2, tank1]
- id: office-floor-s5-d3
  text: go past the trash can, walk into the lounge, turn left.
  start: {x: 13.0, y: 19.0, theta: 0.0}
  path: [g-20_5, g-21_5, g-22_5, g-23_5, g-24_5, g-25_5, g-25_6, g-25_7, g-25_8, g-25_9, g-25_10, g-25_9, g-25_8, g-25_7,
    g-25_6, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0, g-24_0, g-23_0, g-22_0, g-21_0, g-20_0, g-19_0, g-18_0, g-17_0,
    g-16_0, g-16_1, g-17_1, g-18_1]
  segments:
  - [0, 10]
  - [10, 30]
  - [30, 32]
  landmarks: [trash_can1, room9, null]
- id: office-floor-s5-d4
  text: go past the whiteboard, go to the lab.
  start: {x: 7.0, y: 17.0, theta: 1.570796}
  path: [g-26_3, g-26_2, g-26_1, g-26_0, g-26_-1, g-26_-2, g-26_-3, g-26_-4, g-26_-5, g-26_-6, g-26_-7, g-26_-8, g-26_-9,
    g-26_-10, g-26_-11, g-26_-10, g-26_-9, g-26_-8, g-26_-7, g-26_-6, g-26_-5, g-26_-4, g-26_-3, g-26_-2, g-25_-1, g-24_-1,
    g-23_-1, g-22_-1, g-21_-1, g-20_-1, g-19_-1, g-18_-1, g-18_-2, g-18_-3, g-18_-4, g-17_-5, g-16_-5]
  segments:
  - [0, 14]
  - [14, 36]
  landmarks: [whiteboard1, room3]
- id: office-floor-s5-d5
  text: go to the tank, walk to the stairs.
  start: {x: 13.0, y: 22.0, theta: 3.141593}
  path: [g-20_8, g-21_8, g-22_7, g-23_6, g-24_5, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0, g-24_0, g-23_0, g-22_0, g-21_0,
    g-20_0, g-19_0, g-18_0, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1]
  segments:
  - [0, 23]
  - [23, 27]
  landmarks: [tank1, stairs1]
- id: office-floor-s5-d6
  text: go to the lounge, go into the kitchen, turn left.
  start: {x: 34.0, y: 9.0, theta: 1.570796}
  path: [g1_-5, g1_-4, g1_-3, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-7_-1, g-8_-1, g-9_-1,
    g-10_-1, g-11_-1, g-12_-1, g-13_-1, g-14_-1, g-15_-1, g-16_0, g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0,
    g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_-1, g1_-2, g2_-2, g3_-2]
  segments:
  - [0, 22]
  - [22, 41]
  - [41, 43]
  landmarks: [room9, room6, null]
- id: office-floor-s5-d7
  text: go through the door, turn left to the phone, walk towards the desk.
  start: {x: 29.0, y: 11.0, theta: 3.141593}
  path: [g-4_-3, g-4_-4, g-4_-5, g-4_-6, g-5_-7, g-6_-7, g-7_-7, g-7_-8, g-7_-9, g-7_-10, g-7_-11, g-6_-12, g-6_-11, g-6_-10,
    g-6_-9, g-6_-8, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_0, g-2_1, g-2_2, g-2_3,
    g-2_4, g-2_5, g-2_6, g-3_7]
  segments:
  - [0, 6]
  - [6, 11]
  - [11, 33]
  landmarks: [door5, phone1, desk5]
- id: office-floor-s5-d8
  text: go towards the stair, go past the desk, walk towards the cabinet, walk past the tank.
  start: {x: 15.0, y: 13.0, theta: 0.0}
  path: [g-18_-1, g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1,
    g-5_-1, g-4_-1, g-3_-1, g-2_0, g-2_1, g-3_2, g-3_3, g-3_4, g-3_5, g-3_6, g-3_7, g-3_8, g-3_9, g-3_10, g-3_9, g-3_8, g-3_7,
    g-3_6, g-3_5, g-3_4, g-3_3, g-3_2, g-2_1, g-2_0, g-3_0, g-4_0, g-5_0, g-6_0, g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1,
    g-12_-1, g-13_-1, g-14_-1, g-15_-1]
  segments:
  - [0, 10]
  - [10, 26]
  - [26, 33]
  - [33, 49]
  landmarks: [stairs1, desk5, cabinet6, tank1]
- id: office-floor-s5-d9
  text: go to the office.
  start: {x: 31.0, y: 6.0, theta: 3.141593}
  path: [g-2_-8, g-3_-8, g-4_-8, g-5_-7, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_0,
    g-2_1]
  segments:
  - [0, 15]
  landmarks: [room11]
- id: office-floor-s5-d10
  text: turn left, turn left, go through the door.
  start: {x: 3.0, y: 23.0, theta: 3.141593}
  path: [g-30_9, g-30_8, g-30_7, g-30_6, g-30_5, g-29_5, g-28_5, g-27_5, g-27_6, g-27_7, g-26_7, g-25_7]
  segments:
  - [0, 4]
  - [4, 7]
  - [7, 11]
  landmarks: [null, null, door7]
- id: office-floor-s5-d11
  text: go to the cabinets, go through the door near the stair.
  start: {x: 36.0, y: 25.0, theta: -1.570796}
  path: [g3_11, g3_10, g3_9, g3_8, g3_7, g3_6, g3_5, g3_4, g3_3, g2_2, g1_1, g1_0, g0_0, g-1_0, g-2_0, g-3_0, g-4_0, g-5_0,
    g-6_0, g-7_0, g-8_0, g-9_0, g-9_1, g-9_2]
  segments:
  - [0, 6]
  - [6, 23]
  landmarks: [cabinet7, door10]
- id: office-floor-s5-d12
  text: go through the door near the stairs, turn left.
  start: {x: 17.0, y: 25.0, theta: 1.570796}
  path: [g-16_11, g-16_10, g-16_9, g-16_8, g-16_7, g-16_6, g-16_5, g-16_4, g-16_3, g-16_2, g-16_1, g-16_0, g-15_0, g-14_0,
    g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-9_1, g-9_2, g-10_2, g-11_2, g-12_2, g-13_2]
  segments:
  - [0, 20]
  - [20, 24]
  landmarks: [door10, null]
- id: office-floor-s5-d13
  text: turn left, go through the door near the stair, go to the tank, walk towards the microwave.
  start: {x: 34.0, y: 3.0, theta: 1.570796}
  path: [g1_-11, g0_-11, g-1_-11, g-1_-10, g-1_-9, g-1_-8, g-1_-7, g-1_-6, g-1_-5, g0_-4, g1_-3, g1_-2, g1_-1, g0_-1, g-1_-1,
    g-2_-1, g-3_-1, g-4_-1, g-5_0, g-6_0, g-7_0, g-8_0, g-9_0, g-9_1, g-9_2, g-9_1, g-9_0, g-10_0, g-11_0, g-12_-1, g-11_-1,
    g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g1_-2, g1_-3, g1_-4, g2_-5,
    g3_-6]
  segments:
  - [0, 2]
  - [2, 24]
  - [24, 29]
  - [29, 47]
  landmarks: [null, door10, tank1, microwave1]
- id: office-floor-s5-d14
  text: go to the door that is after the tank.
  start: {x: 18.0, y: 17.0, theta: -1.570796}
  path: [g-15_3, g-15_2, g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_-1, g-11_-1, g-10_-1, g-9_0]
  segments:
  - [0, 10]
  landmarks: [door10]
- id: office-floor-s5-d15
  text: go towards the door after the tank.
  start: {x: 9.0, y: 1.0, theta: 0.0}
  path: [g-24_-13, g-24_-12, g-24_-11, g-24_-10, g-23_-9, g-22_-8, g-21_-7, g-21_-6, g-21_-5, g-20_-4, g-19_-3, g-18_-3, g-18_-2,
    g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_0]
  segments:
  - [0, 21]
  landmarks: [door10]
- id: office-floor-s5-d16
  text: head to the water fountain, go through the door.
  start: {x: 14.0, y: 25.0, theta: 3.141593}
  path: [g-19_11, g-19_10, g-20_9, g-21_8, g-22_7, g-23_6, g-24_5, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0, g-25_-1,
    g-25_-2, g-25_-3, g-25_-4, g-25_-5, g-25_-6, g-25_-7, g-25_-8, g-25_-9, g-25_-10, g-25_-11, g-26_-12, g-27_-12, g-28_-12]
  segments:
  - [0, 21]
  - [21, 26]
  landmarks: [water_fountain2, door1]
- id: office-floor-s5-d17
  text: go to the lounge, walk to the stairs.
  start: {x: 29.0, y: 7.0, theta: 0.0}
  path: [g-4_-7, g-5_-7, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1, g-12_-1,
    g-13_-1, g-14_-1, g-15_-1, g-16_0, g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-8_-1]
  segments:
  - [0, 18]
  - [18, 27]
  landmarks: [room9, stairs1]
- id: office-floor-s5-d18
  text: turn right, walk into the lab, head to the desk.
  start: {x: 35.0, y: 4.0, theta: -1.570796}
  path: [g2_-10, g1_-10, g0_-10, g-1_-10, g-1_-9, g-1_-8, g-1_-7, g-1_-6, g-1_-5, g-1_-4, g0_-3, g1_-2, g1_-1, g1_0, g1_1,
    g1_0, g0_0, g-1_0, g-2_0, g-2_1, g-2_2, g-2_3, g-2_4, g-2_5, g-2_6, g-3_7]
  segments:
  - [0, 3]
  - [3, 14]
  - [14, 25]
  landmarks: [null, room12, desk5]
- id: office-floor-s5-d19
  text: walk to the phone, walk past the tank, go to the door that is after the tank, walk into the kitchen, walk towards
    the desk.
  start: {x: 24.0, y: 18.0, theta: -1.570796}
  path: [g-9_4, g-9_3, g-9_2, g-9_1, g-9_0, g-8_0, g-7_-1, g-7_-2, g-7_-3, g-7_-4, g-7_-5, g-7_-6, g-7_-7, g-7_-8, g-7_-9,
    g-7_-10, g-7_-11, g-6_-12, g-6_-11, g-6_-10, g-6_-9, g-6_-8, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-7_-1, g-8_-1,
    g-9_-1, g-10_-1, g-11_-1, g-12_-1, g-13_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0,
    g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_-1, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_0, g-2_1, g-2_2, g-2_3, g-3_4, g-3_5, g-3_6,
    g-3_7]
  segments:
  - [0, 17]
  - [17, 35]
  - [35, 40]
  - [40, 51]
  - [51, 62]
  landmarks: [phone1, tank1, door10, room6, desk5]
- id: office-floor-s5-d20
  text: go towards the staircase, go to the photocopier, go to the office.
  start: {x: 8.0, y: 7.0, theta: -1.570796}
  path: [g-25_-7, g-25_-6, g-25_-5, g-25_-4, g-25_-3, g-25_-2, g-25_-1, g-24_-1, g-23_-1, g-22_-1, g-21_-1, g-20_-1, g-19_-1,
    g-18_-1, g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_0, g-7_1, g-7_2,
    g-7_3, g-7_4, g-7_5, g-7_6, g-7_7, g-7_8, g-7_9, g-7_8, g-7_7, g-7_6, g-7_5, g-7_4, g-7_3, g-7_2, g-7_1, g-6_0, g-5_0,
    g-4_0, g-3_0, g-2_0, g-2_1]
  segments:
  - [0, 23]
  - [23, 33]
  - [33, 47]
  landmarks: [stairs1, copier1, room11]
- id: office-floor-s5-d21
  text: go to the stair.
  start: {x: 8.0, y: 10.0, theta: -1.570796}
  path: [g-25_-4, g-25_-3, g-25_-2, g-25_-1, g-24_-1, g-23_-1, g-22_-1, g-21_-1, g-20_-1, g-19_-1, g-18_-1, g-17_-1, g-16_-1,
    g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1]
  segments:
  - [0, 20]
  landmarks: [stairs1]
- id: office-floor-s5-d22
  text: go towards the door after the stairs.
  start: {x: 34.0, y: 6.0, theta: 1.570796}
  path: [g1_-8, g1_-7, g1_-6, g1_-5, g1_-4, g1_-3, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-7_-1,
    g-8_-1, g-9_0]
  segments:
  - [0, 17]
  landmarks: [door10]
- id: office-floor-s5-d23
  text: turn right, go through the door.
  start: {x: 14.0, y: 18.0, theta: 3.141593}
  path: [g-19_4, g-19_5, g-19_6, g-19_7, g-19_8, g-20_8, g-21_8, g-22_7, g-23_6, g-24_5, g-25_5, g-26_5]
  segments:
  - [0, 4]
  - [4, 11]
  landmarks: [null, door8]
- id: office-floor-s5-d24
  text: go towards the whiteboard, turn left, go to the desk.
  start: {x: 32.0, y: 7.0, theta: -1.570796}
  path: [g-1_-7, g-1_-6, g-1_-5, g-1_-4, g0_-3, g1_-2, g1_-1, g1_0, g1_1, g1_2, g1_3, g1_4, g1_5, g2_6, g1_7, g0_8, g0_7,
    g0_6, g0_5, g0_4, g0_3, g0_2, g1_1, g1_0, g0_0, g-1_0, g-2_0, g-2_1, g-2_2, g-2_3, g-2_4, g-2_5, g-2_6, g-3_7]
  segments:
  - [0, 13]
  - [13, 15]
  - [15, 33]
  landmarks: [whiteboard5, null, desk5]
