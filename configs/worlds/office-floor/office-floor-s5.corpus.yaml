world: office-floor-s5.yaml
directions:
- id: office-floor-s5-d1
  text: go through the door, walk past the fountain, go into the lounge, head to the microwave.
  start: {x: 1.0, y: 19.0, theta: -1.570796}
  path: [g-32_5, g-31_5, g-30_5, g-29_5, g-28_6, g-27_7, g-26_7, g-25_7, g-25_6, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0,
    g-25_-1, g-25_-2, g-25_-3, g-25_-4, g-25_-5, g-25_-6, g-25_-7, g-25_-8, g-25_-9, g-25_-10, g-25_-11, g-25_-10, g-25_-9,
    g-25_-8, g-25_-7, g-25_-6, g-25_-5, g-25_-4, g-25_-3, g-25_-2, g-25_-1, g-24_-1, g-23_-1, g-22_-1, g-21_-1, g-20_-1, g-19_-1,
    g-18_-1, g-17_-1, g-16_0, g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0,
    g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_-1, g1_-2, g1_-3, g1_-4, g2_-5, g3_-6]
  segments:
  - [0, 7]
  - [7, 25]
  - [25, 45]
  - [45, 68]
  landmarks: [door7, water_fountain2, room9, microwave1]
- id: office-floor-s5-d2
  text: go through the door near the stairs, go towards the phone.
  start: {x: 12.0, y: 13.0, theta: 0.0}
  path: [g-21_-1, g-20_-1, g-19_-1, g-18_-1, g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_0,
    g-9_1, g-9_2, g-9_1, g-9_0, g-8_0, g-7_-1, g-7_-2, g-7_-3, g-7_-4, g-6_-5, g-6_-6, g-6_-7, g-6_-8, g-6_-9, g-6_-10, g-6_-11,
    g-6_-12]
  segments:
  - [0, 14]
  - [14, 29]
  landmarks: [door10, phone1]
- id: office-floor-s5-d3
  text: walk towards the whiteboard.
  start: {x: 23.0, y: 14.0, theta: 0.0}
  path: [g-10_0, g-9_0, g-9_1, g-9_2, g-9_3, g-9_4, g-9_5, g-9_6, g-9_7, g-9_8, g-9_9]
  segments:
  - [0, 10]
  landmarks: [whiteboard4]
- id: office-floor-s5-d4
  text: go through the door, turn left, go towards the cabinet, go to the lounge, walk into the bathroom.
  start: {x: 0.0, y: 4.0, theta: 1.570796}
  path: [g-33_-10, g-32_-10, g-31_-10, g-30_-10, g-29_-10, g-28_-11, g-27_-12, g-26_-12, g-25_-12, g-25_-11, g-25_-10, g-25_-9,
    g-25_-10, g-25_-11, g-26_-12, g-27_-12, g-27_-13, g-27_-12, g-26_-12, g-26_-11, g-26_-10, g-26_-9, g-26_-8, g-26_-7, g-26_-6,
    g-26_-5, g-26_-4, g-26_-3, g-26_-2, g-25_-1, g-24_-1, g-23_-1, g-22_-1, g-21_-1, g-20_-1, g-19_-1, g-18_-1, g-17_-1, g-16_0,
    g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-8_0, g-7_-1, g-7_-2, g-7_-3, g-7_-4, g-7_-5,
    g-8_-5]
  segments:
  - [0, 8]
  - [8, 11]
  - [11, 16]
  - [16, 39]
  - [39, 54]
  landmarks: [door1, null, cabinet1, room9, room4]
- id: office-floor-s5-d5
  text: turn left to the trash, go to the lounge, walk to the stairs.
  start: {x: 10.0, y: 19.0, theta: 1.570796}
  path: [g-23_5, g-24_5, g-25_5, g-25_6, g-25_7, g-25_6, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0, g-24_0, g-23_0, g-22_0,
    g-21_0, g-20_0, g-19_0, g-18_0, g-17_0, g-16_0, g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-9_0,
    g-8_-1]
  segments:
  - [0, 4]
  - [4, 21]
  - [21, 30]
  landmarks: [trash_can1, room9, stairs1]
- id: office-floor-s5-d6
  text: go to the lounge, go into the kitchen, go straight to the table.
  start: {x: 34.0, y: 9.0, theta: 1.570796}
  path: [g1_-5, g1_-4, g1_-3, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-7_-1, g-8_-1, g-9_-1,
    g-10_-1, g-11_-1, g-12_-1, g-13_-1, g-14_-1, g-15_-1, g-16_0, g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0,
    g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-1_0, g0_0, g1_-1, g1_-2, g1_-3, g1_-4, g0_-5, g-1_-6]
  segments:
  - [0, 22]
  - [22, 41]
  - [41, 45]
  landmarks: [room9, room6, table3]
- id: office-floor-s5-d7
  text: walk to the whiteboard, head to the water fountain.
  start: {x: 22.0, y: 6.0, theta: -1.570796}
  path: [g-11_-8, g-10_-7, g-9_-6, g-8_-5, g-7_-5, g-7_-6, g-6_-7, g-5_-7, g-4_-8, g-3_-9, g-2_-10, g-3_-9, g-4_-8, g-5_-7,
    g-6_-7, g-6_-8, g-6_-9, g-6_-10, g-6_-11, g-6_-12, g-6_-13, g-6_-14]
  segments:
  - [0, 10]
  - [10, 21]
  landmarks: [whiteboard3, water_fountain1]
- id: office-floor-s5-d8
  text: walk into the kitchen, go towards the water fountain, go past the tank.
  start: {x: 29.0, y: 0.0, theta: 1.570796}
  path: [g-4_-14, g-4_-13, g-4_-12, g-4_-11, g-4_-10, g-4_-9, g-4_-8, g-5_-7, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2,
    g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1,
    g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-6_-7, g-6_-8, g-6_-9, g-6_-10, g-6_-11, g-6_-12, g-6_-13, g-6_-14, g-6_-13,
    g-6_-12, g-6_-11, g-6_-10, g-6_-9, g-6_-8, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-7_-1, g-8_-1, g-9_-1, g-10_-1,
    g-11_-1, g-12_-1, g-13_-1, g-14_-1, g-15_-1]
  segments:
  - [0, 22]
  - [22, 43]
  - [43, 64]
  landmarks: [room6, water_fountain1, tank1]
- id: office-floor-s5-d9
  text: go to the office.
  start: {x: 31.0, y: 6.0, theta: 3.141593}
  path: [g-2_-8, g-3_-8, g-4_-8, g-5_-7, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_0,
    g-2_1]
  segments:
  - [0, 15]
  landmarks: [room11]
- id: office-floor-s5-d10
  text: turn left, turn right, head to the whiteboard.
  start: {x: 3.0, y: 23.0, theta: 3.141593}
  path: [g-30_9, g-30_8, g-30_7, g-30_6, g-30_5, g-31_5, g-32_5, g-31_5, g-30_5, g-29_5, g-28_6, g-27_7, g-26_7, g-26_6, g-26_5,
    g-26_4, g-26_3, g-26_2, g-26_1, g-26_0, g-26_-1, g-26_-2, g-26_-3, g-26_-4, g-26_-5, g-26_-6, g-26_-7, g-26_-8, g-26_-9]
  segments:
  - [0, 4]
  - [4, 6]
  - [6, 28]
  landmarks: [null, null, whiteboard1]
- id: office-floor-s5-d11
  text: turn right to the cabinet.
  start: {x: 10.0, y: 26.0, theta: 0.0}
  path: [g-23_12, g-23_11, g-23_10, g-23_9, g-23_8, g-23_7, g-23_6, g-23_5, g-23_4, g-24_3]
  segments:
  - [0, 9]
  landmarks: [cabinet5]
- id: office-floor-s5-d12
  text: walk straight to the fountain, walk towards the tank, go past the stairs, walk into the lounge, walk to the phone.
  start: {x: 9.0, y: 15.0, theta: 1.570796}
  path: [g-24_1, g-24_2, g-24_3, g-24_4, g-24_5, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0, g-25_-1, g-25_-2, g-25_-3,
    g-25_-4, g-25_-5, g-25_-6, g-25_-7, g-25_-8, g-25_-9, g-25_-8, g-25_-7, g-25_-6, g-25_-5, g-25_-4, g-25_-3, g-25_-2, g-25_-1,
    g-24_-1, g-23_-1, g-22_-1, g-21_-1, g-20_-1, g-19_-1, g-18_-1, g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1,
    g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-5_-1, g-6_-1, g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1, g-12_-1, g-13_-1, g-14_-1,
    g-15_-1, g-16_0, g-16_1, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0, g-9_0, g-8_0, g-7_-1, g-7_-2, g-7_-3,
    g-7_-4, g-7_-5, g-7_-6, g-7_-7, g-7_-8, g-7_-9, g-7_-10, g-7_-11, g-6_-12]
  segments:
  - [0, 19]
  - [19, 40]
  - [40, 47]
  - [47, 59]
  - [59, 80]
  landmarks: [water_fountain2, tank1, stairs1, room9, phone1]
- id: office-floor-s5-d13
  text: head to the microwave, walk to the refrigerator, head to the desk, go to the fountain.
  start: {x: 35.0, y: 4.0, theta: 0.0}
  path: [g2_-10, g2_-9, g2_-8, g2_-7, g3_-6, g3_-7, g3_-8, g3_-9, g3_-10, g3_-11, g3_-12, g3_-13, g3_-12, g3_-11, g3_-10,
    g3_-9, g3_-8, g3_-7, g2_-6, g1_-5, g1_-4, g1_-3, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_0, g-2_1, g-2_2, g-2_3, g-2_4, g-2_5,
    g-2_6, g-3_7, g-3_6, g-3_5, g-3_4, g-3_3, g-3_2, g-2_1, g-2_0, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-6_-2, g-6_-3, g-6_-4,
    g-6_-5, g-6_-6, g-6_-7, g-6_-8, g-6_-9, g-6_-10, g-6_-11, g-6_-12, g-6_-13, g-6_-14]
  segments:
  - [0, 4]
  - [4, 11]
  - [11, 33]
  - [33, 57]
  landmarks: [microwave1, refrigerator1, desk5, water_fountain1]
- id: office-floor-s5-d14
  text: walk into the kitchen, go towards the door after the tank.
  start: {x: 33.0, y: 23.0, theta: 0.0}
  path: [g0_9, g0_8, g0_7, g0_6, g0_5, g0_4, g0_3, g0_2, g1_1, g1_0, g1_-1, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1,
    g-5_-1, g-6_-1, g-7_-1, g-8_-1, g-9_-1, g-10_-1, g-11_-1, g-12_-1, g-13_-1, g-14_-1, g-15_-1, g-16_0]
  segments:
  - [0, 11]
  - [11, 29]
  landmarks: [room6, door9]
- id: office-floor-s5-d15
  text: head to the water fountain, go through the door.
  start: {x: 14.0, y: 25.0, theta: 3.141593}
  path: [g-19_11, g-19_10, g-20_9, g-21_8, g-22_7, g-23_6, g-24_5, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0, g-25_-1,
    g-25_-2, g-25_-3, g-25_-4, g-25_-5, g-25_-6, g-25_-7, g-25_-8, g-25_-9, g-25_-10, g-25_-11, g-26_-12, g-27_-12, g-28_-12]
  segments:
  - [0, 21]
  - [21, 26]
  landmarks: [water_fountain2, door1]
- id: office-floor-s5-d16
  text: go towards the microwave, go into the bathroom.
  start: {x: 29.0, y: 7.0, theta: 0.0}
  path: [g-4_-7, g-5_-7, g-6_-7, g-6_-6, g-6_-5, g-6_-4, g-6_-3, g-6_-2, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1,
    g1_-1, g1_-2, g1_-3, g1_-4, g2_-5, g3_-6, g3_-5, g3_-4, g2_-3, g1_-2, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1,
    g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-7_-5, g-8_-5]
  segments:
  - [0, 20]
  - [20, 37]
  landmarks: [microwave1, room4]
- id: office-floor-s5-d17
  text: walk past the whiteboard.
  start: {x: 5.0, y: 21.0, theta: 1.570796}
  path: [g-28_7, g-27_7, g-26_7, g-26_6, g-26_5, g-26_4, g-26_3, g-26_2, g-26_1, g-26_0, g-26_-1, g-26_-2, g-26_-3, g-26_-4,
    g-26_-5, g-26_-6, g-26_-7, g-26_-8, g-26_-9, g-26_-10, g-26_-11, g-26_-12]
  segments:
  - [0, 21]
  landmarks: [whiteboard1]
- id: office-floor-s5-d18
  text: go to the office, walk towards the refrigerator, go towards the desk.
  start: {x: 34.0, y: 13.0, theta: 3.141593}
  path: [g1_-1, g0_-1, g-1_-1, g-2_0, g-2_1, g-2_0, g-1_0, g0_0, g1_-1, g1_-2, g1_-3, g1_-4, g2_-5, g2_-6, g2_-7, g2_-8, g2_-9,
    g2_-10, g2_-11, g2_-12, g3_-13, g3_-12, g3_-11, g3_-10, g3_-9, g3_-8, g3_-7, g2_-6, g1_-5, g1_-4, g1_-3, g1_-2, g1_-1,
    g0_-1, g-1_-1, g-2_0, g-2_1, g-2_2, g-2_3, g-2_4, g-2_5, g-2_6, g-3_7]
  segments:
  - [0, 4]
  - [4, 20]
  - [20, 42]
  landmarks: [room11, refrigerator1, desk5]
- id: office-floor-s5-d19
  text: go through the door, walk towards the staircase, go to the photocopier.
  start: {x: 5.0, y: 16.0, theta: 1.570796}
  path: [g-28_2, g-28_3, g-28_4, g-28_5, g-28_6, g-27_7, g-26_7, g-25_7, g-25_6, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0,
    g-24_0, g-23_0, g-22_0, g-21_0, g-20_0, g-19_0, g-18_0, g-17_0, g-16_0, g-15_0, g-14_0, g-13_0, g-12_0, g-11_0, g-10_0,
    g-9_0, g-8_-1, g-7_0, g-7_1, g-7_2, g-7_3, g-7_4, g-7_5, g-7_6, g-7_7, g-7_8, g-7_9]
  segments:
  - [0, 7]
  - [7, 31]
  - [31, 41]
  landmarks: [door7, stairs1, copier1]
- id: office-floor-s5-d20
  text: go to the office, walk to the desk, continue past the staircase, walk towards the microwave.
  start: {x: 18.0, y: 19.0, theta: 3.141593}
  path: [g-15_5, g-15_4, g-15_3, g-15_2, g-16_1, g-16_0, g-17_-1, g-17_-2, g-18_-3, g-19_-3, g-19_-4, g-19_-5, g-19_-6, g-20_-7,
    g-21_-8, g-22_-9, g-23_-10, g-24_-11, g-24_-10, g-24_-9, g-24_-8, g-23_-7, g-22_-6, g-21_-5, g-20_-4, g-19_-3, g-18_-3,
    g-18_-2, g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_-1, g-11_-1, g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-5_-1,
    g-4_-1, g-3_-1, g-2_-1, g-1_-1, g0_-1, g1_-1, g1_-2, g1_-3, g1_-4, g2_-5, g3_-6]
  segments:
  - [0, 9]
  - [9, 17]
  - [17, 39]
  - [39, 51]
  landmarks: [room2, desk2, stairs1, microwave1]
- id: office-floor-s5-d21
  text: go through the door, turn left to the refrigerator.
  start: {x: 24.0, y: 21.0, theta: 3.141593}
  path: [g-9_7, g-9_6, g-9_5, g-9_4, g-9_3, g-9_2, g-9_1, g-9_0, g-9_-1, g-8_-1, g-7_-1, g-6_-1, g-5_-1, g-4_-1, g-3_-1, g-2_-1,
    g-1_-1, g0_-1, g1_-1, g1_-2, g1_-3, g1_-4, g1_-5, g1_-6, g1_-7, g1_-8, g1_-9, g1_-10, g1_-11, g2_-12, g3_-13]
  segments:
  - [0, 8]
  - [8, 30]
  landmarks: [door10, refrigerator1]
- id: office-floor-s5-d22
  text: turn right, turn left towards the whiteboard, go through the door.
  start: {x: 4.0, y: 26.0, theta: -1.570796}
  path: [g-29_12, g-30_12, g-31_12, g-31_11, g-30_10, g-29_9, g-28_8, g-27_7, g-26_7, g-26_6, g-26_5, g-26_4, g-26_3, g-26_2,
    g-26_1, g-26_0, g-26_-1, g-26_-2, g-26_-3, g-26_-4, g-26_-5, g-26_-6, g-26_-7, g-26_-8, g-26_-9, g-26_-10, g-26_-11, g-26_-12,
    g-27_-12, g-28_-12]
  segments:
  - [0, 2]
  - [2, 24]
  - [24, 29]
  landmarks: [null, whiteboard1, door1]
- id: office-floor-s5-d23
  text: walk into the office, walk past the copier, walk towards the tank, head to the phone.
  start: {x: 14.0, y: 13.0, theta: 3.141593}
  path: [g-19_-1, g-18_-1, g-18_-2, g-18_-3, g-19_-3, g-18_-3, g-18_-2, g-17_-1, g-16_-1, g-15_-1, g-14_-1, g-13_-1, g-12_0,
    g-11_0, g-10_0, g-9_0, g-8_0, g-7_0, g-7_1, g-7_2, g-7_3, g-7_4, g-7_5, g-7_6, g-7_7, g-7_8, g-7_9, g-7_10, g-7_11, g-7_10,
    g-7_9, g-7_8, g-7_7, g-7_6, g-7_5, g-7_4, g-7_3, g-7_2, g-7_1, g-7_0, g-8_0, g-9_0, g-10_0, g-11_0, g-12_-1, g-11_-1,
    g-10_-1, g-9_-1, g-8_-1, g-7_-1, g-7_-2, g-7_-3, g-7_-4, g-7_-5, g-7_-6, g-7_-7, g-7_-8, g-7_-9, g-7_-10, g-7_-11, g-6_-12]
  segments:
  - [0, 4]
  - [4, 28]
  - [28, 44]
  - [44, 60]
  landmarks: [room2, copier1, tank1, phone1]
- id: office-floor-s5-d24
  text: go past the fountain, go into the lounge.
  start: {x: 8.0, y: 24.0, theta: 1.570796}
  path: [g-25_10, g-25_9, g-25_8, g-25_7, g-25_6, g-25_5, g-25_4, g-25_3, g-25_2, g-25_1, g-25_0, g-25_-1, g-25_-2, g-25_-3,
    g-25_-4, g-25_-5, g-25_-6, g-25_-7, g-25_-8, g-25_-9, g-25_-10, g-25_-11, g-25_-10, g-25_-9, g-25_-8, g-25_-7, g-25_-6,
    g-25_-5, g-25_-4, g-25_-3, g-25_-2, g-25_-1, g-24_-1, g-23_-1, g-22_-1, g-21_-1, g-20_-1, g-19_-1, g-18_-1, g-17_-1, g-16_0,
    g-16_1]
  segments:
  - [0, 21]
  - [21, 41]
  landmarks: [water_fountain2, room9]
