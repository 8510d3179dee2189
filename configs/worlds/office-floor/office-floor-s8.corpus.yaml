world: office-floor-s8.yaml
directions:
- id: office-floor-s8-d1
  text: turn right to the fountain, walk to the trash can, walk to the microwave, turn left, continue past the whiteboard.
  start: {x: 34.0, y: 21.0, theta: 0.0}
  path: [g22_11, g22_10, g22_9, g22_8, g21_7, g20_6, g19_5, g19_4, g19_3, g18_2, g17_2, g17_3, g17_4, g17_5, g17_6, g17_7,
    g17_8, g17_7, g17_6, g17_5, g17_4, g17_3, g17_2, g17_1, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_-1, g9_-2,
    g9_-3, g9_-4, g9_-5, g8_-6, g8_-5, g8_-4, g8_-3, g8_-2, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1,
    g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-6_-2, g-6_-3, g-6_-4, g-6_-5, g-6_-6, g-5_-6, g-4_-6, g-4_-5, g-4_-4,
    g-5_-3, g-6_-2, g-6_-1, g-5_0, g-4_0, g-3_0, g-3_1, g-3_2, g-3_3]
  segments:
  - [0, 16]
  - [16, 36]
  - [36, 60]
  - [60, 62]
  - [62, 73]
  landmarks: [water_fountain1, trash_can1, microwave1, null, whiteboard2]
- id: office-floor-s8-d2
  text: go through the door.
  start: {x: 34.0, y: 21.0, theta: 3.141593}
  path: [g22_11, g22_10, g22_9, g22_8, g21_7, g20_6, g19_5, g19_4, g19_3, g18_2, g17_2, g16_2]
  segments:
  - [0, 11]
  landmarks: [door11]
- id: office-floor-s8-d3
  text: go towards the elevator, walk past the staircase.
  start: {x: 28.0, y: 15.0, theta: 0.0}
  path: [g16_5, g16_4, g16_3, g16_2, g16_1, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_-1, g9_-2, g9_-3, g9_-4, g9_-5,
    g9_-6, g9_-7, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4, g9_-3, g9_-2, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1,
    g0_-1, g-1_-1, g-2_-1, g-2_-2, g-2_-3, g-2_-4, g-2_-5]
  segments:
  - [0, 19]
  - [19, 40]
  landmarks: [elevator1, stairs1]
- id: office-floor-s8-d4
  text: go past the stair, turn right towards the elevator, go through the door near the stair.
  start: {x: 17.0, y: 2.0, theta: 0.0}
  path: [g5_-8, g4_-8, g3_-8, g2_-7, g1_-6, g0_-5, g-1_-4, g-2_-4, g-2_-3, g-2_-2, g-2_-1, g-2_0, g-1_0, g0_0, g1_0, g2_0,
    g3_0, g4_0, g5_0, g6_0, g7_0, g8_-1, g8_-2, g8_-3, g8_-4, g8_-5, g8_-6, g8_-7, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4, g9_-3,
    g9_-2, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-2_-2, g-2_-3, g-2_-4, g-1_-4,
    g0_-4]
  segments:
  - [0, 11]
  - [11, 28]
  - [28, 50]
  landmarks: [stairs1, elevator1, door3]
- id: office-floor-s8-d5
  text: go through the door, head to the whiteboard.
  start: {x: 7.0, y: 19.0, theta: -1.570796}
  path: [g-5_9, g-5_8, g-5_7, g-4_6, g-3_6, g-2_6, g-2_5, g-2_4, g-2_3, g-2_2, g-3_1]
  segments:
  - [0, 5]
  - [5, 10]
  landmarks: [door7, whiteboard2]
- id: office-floor-s8-d6
  text: turn left, turn right, go through the door near the stair, turn left, head to the tank.
  start: {x: 1.0, y: 19.0, theta: -1.570796}
  path: [g-11_9, g-10_9, g-9_9, g-8_9, g-8_8, g-8_7, g-8_6, g-8_5, g-8_4, g-8_3, g-9_2, g-10_1, g-10_0, g-9_0, g-8_0, g-7_0,
    g-6_0, g-5_0, g-4_0, g-3_-1, g-3_-2, g-3_-3, g-2_-4, g-1_-4, g0_-4, g0_-3, g0_-2, g0_-3, g-1_-4, g-2_-4, g-2_-3, g-2_-2,
    g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_-1, g4_-1, g5_-1, g6_-1, g7_-1, g8_0, g8_1, g8_2, g8_3, g8_4, g8_5, g8_6, g9_7]
  segments:
  - [0, 3]
  - [3, 6]
  - [6, 24]
  - [24, 26]
  - [26, 49]
  landmarks: [null, null, door3, null, tank1]
- id: office-floor-s8-d7
  text: head to the cabinet, go through the door.
  start: {x: 34.0, y: 12.0, theta: -1.570796}
  path: [g22_2, g22_3, g22_4, g22_5, g22_6, g22_7, g21_8, g20_9, g20_8, g20_7, g20_6, g20_5, g20_4, g19_3, g18_2, g17_2, g16_2]
  segments:
  - [0, 7]
  - [7, 16]
  landmarks: [cabinet6, door11]
- id: office-floor-s8-d8
  text: walk to the tank, go straight to the cabinets, walk past the trash can.
  start: {x: 33.0, y: 8.0, theta: 3.141593}
  path: [g21_-2, g22_-2, g22_-1, g21_-1, g20_-1, g19_-1, g18_-1, g17_-1, g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1,
    g9_0, g9_1, g9_2, g9_3, g9_4, g9_5, g9_6, g9_7, g9_8, g9_9, g8_10, g7_10, g7_9, g7_8, g7_7, g6_6, g6_5, g6_6, g6_7, g6_8,
    g6_9, g7_10, g8_10, g8_9, g8_8, g8_7, g8_6, g8_5, g8_4, g8_3, g8_2, g8_1, g8_0, g8_-1, g8_-2, g8_-3, g8_-4, g8_-5, g8_-6,
    g8_-7, g8_-8]
  segments:
  - [0, 22]
  - [22, 31]
  - [31, 55]
  landmarks: [tank1, cabinet5, trash_can1]
- id: office-floor-s8-d9
  text: go through the door, go past the stair, walk towards the trash.
  start: {x: 22.0, y: 15.0, theta: 1.570796}
  path: [g10_5, g11_4, g12_3, g13_2, g14_1, g14_0, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g8_-1, g7_-1, g6_-1, g5_-1,
    g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-2_-2, g-2_-3, g-2_-4, g-2_-5, g-2_-4, g-2_-3, g-2_-2, g-2_-1, g-1_-1,
    g0_-1, g1_-1, g2_-1, g3_-1, g4_-1, g5_-1, g6_-1, g7_-1, g8_-1, g8_-2, g8_-3, g8_-4, g8_-5, g8_-6]
  segments:
  - [0, 6]
  - [6, 26]
  - [26, 45]
  landmarks: [door10, stairs1, trash_can1]
- id: office-floor-s8-d10
  text: walk to the stairs, head to the door that is after the tank, head to the tank.
  start: {x: 5.0, y: 17.0, theta: 0.0}
  path: [g-7_7, g-6_7, g-5_7, g-4_6, g-3_6, g-3_5, g-3_4, g-3_3, g-2_2, g-2_1, g-2_0, g-2_-1, g-2_-2, g-2_-1, g-1_-1, g0_-1,
    g1_-1, g2_-1, g3_-1, g4_-1, g5_-1, g6_-1, g7_-1, g8_0, g8_1, g8_2, g8_3, g8_4, g8_5, g8_6, g9_7, g9_8, g9_9, g8_10, g8_9,
    g8_8, g9_7]
  segments:
  - [0, 12]
  - [12, 33]
  - [33, 36]
  landmarks: [stairs1, door9, tank1]
- id: office-floor-s8-d11
  text: turn right, go through the door, walk to the refrigerator, walk into the conference room, turn left.
  start: {x: 18.0, y: 7.0, theta: -1.570796}
  path: [g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-3, g-1_-4, g-2_-4, g-3_-4, g-3_-3, g-3_-2, g-3_-1, g-4_-1, g-5_-1,
    g-6_-1, g-6_-2, g-5_-2, g-6_-2, g-6_-1, g-7_-1, g-8_-1, g-9_-1, g-10_0, g-10_1, g-11_1, g-12_1]
  segments:
  - [0, 4]
  - [4, 9]
  - [9, 17]
  - [17, 24]
  - [24, 26]
  landmarks: [null, door3, refrigerator1, room6, null]
- id: office-floor-s8-d12
  text: go through the door, turn left.
  start: {x: 29.0, y: 4.0, theta: -1.570796}
  path: [g17_-6, g17_-7, g16_-8, g15_-8, g14_-8, g14_-9, g14_-10]
  segments:
  - [0, 4]
  - [4, 6]
  landmarks: [door4, null]
- id: office-floor-s8-d13
  text: go through the door, head to the trash can, walk to the door that is after the tank.
  start: {x: 35.0, y: 12.0, theta: 1.570796}
  path: [g23_2, g22_2, g21_2, g20_2, g19_2, g18_2, g17_2, g16_2, g16_1, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_-1,
    g9_-2, g9_-3, g9_-4, g9_-5, g8_-6, g8_-5, g8_-4, g8_-3, g8_-2, g8_-1, g8_0, g8_1, g8_2, g8_3, g8_4, g8_5, g8_6, g9_7,
    g9_8, g9_9, g8_10]
  segments:
  - [0, 7]
  - [7, 21]
  - [21, 37]
  landmarks: [door11, trash_can1, door9]
- id: office-floor-s8-d14
  text: turn right, go into the conference room, turn left, walk to the printer.
  start: {x: 5.0, y: 15.0, theta: 1.570796}
  path: [g-7_5, g-6_5, g-5_5, g-4_6, g-3_6, g-3_5, g-3_4, g-3_3, g-3_2, g-3_1, g-3_0, g-4_0, g-5_0, g-6_0, g-7_0, g-8_0, g-9_0,
    g-10_0, g-10_1, g-11_1, g-12_1, g-11_1, g-10_1, g-10_0, g-11_-1, g-11_-2, g-11_-3, g-11_-4, g-10_-5, g-10_-6, g-10_-7,
    g-10_-8, g-10_-9, g-9_-10]
  segments:
  - [0, 2]
  - [2, 18]
  - [18, 20]
  - [20, 33]
  landmarks: [null, room6, null, printer1]
- id: office-floor-s8-d15
  text: turn left, go to the lounge, go to the elevator, go through the door near the fridge.
  start: {x: 25.0, y: 7.0, theta: -1.570796}
  path: [g13_-3, g14_-3, g15_-3, g15_-4, g15_-5, g15_-6, g15_-7, g15_-8, g16_-8, g16_-7, g16_-6, g16_-5, g16_-4, g16_-3, g16_-2,
    g17_-1, g18_-1, g19_-1, g20_-1, g21_-1, g22_-1, g22_-2, g22_-1, g21_-1, g20_-1, g19_-1, g18_-1, g17_-1, g16_-1, g15_-1,
    g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1, g9_-2, g9_-3, g9_-4, g9_-5, g9_-6, g9_-7, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4,
    g9_-3, g9_-2, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1, g-4_-1, g-5_-1, g-6_-1,
    g-6_-2, g-6_-3]
  segments:
  - [0, 2]
  - [2, 21]
  - [21, 42]
  - [42, 65]
  landmarks: [null, room5, elevator1, door2]
- id: office-floor-s8-d16
  text: go into the conference room, walk into the kitchen, turn left.
  start: {x: 9.0, y: 5.0, theta: 1.570796}
  path: [g-3_-5, g-3_-4, g-3_-3, g-3_-2, g-3_-1, g-4_-1, g-5_-1, g-6_-1, g-7_-1, g-8_-1, g-9_-1, g-10_0, g-10_1, g-10_0, g-9_0,
    g-8_0, g-7_0, g-6_-1, g-6_-2, g-5_-2, g-4_-2]
  segments:
  - [0, 12]
  - [12, 18]
  - [18, 20]
  landmarks: [room6, room2, null]
- id: office-floor-s8-d17
  text: go to the tank, go towards the elevator.
  start: {x: 23.0, y: 19.0, theta: 1.570796}
  path: [g11_9, g11_8, g11_7, g11_6, g12_5, g13_4, g14_3, g14_2, g14_1, g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g9_1, g9_2,
    g9_3, g9_4, g9_5, g9_6, g9_7, g9_6, g9_5, g9_4, g9_3, g9_2, g9_1, g9_0, g9_-1, g9_-2, g9_-3, g9_-4, g9_-5, g9_-6, g9_-7,
    g9_-8]
  segments:
  - [0, 21]
  - [21, 36]
  landmarks: [tank1, elevator1]
- id: office-floor-s8-d18
  text: go through the door, go through the door near the staircase.
  start: {x: 0.0, y: 5.0, theta: 1.570796}
  path: [g-12_-5, g-12_-4, g-12_-3, g-11_-2, g-11_-1, g-11_0, g-10_0, g-9_0, g-8_0, g-7_0, g-6_0, g-5_0, g-4_0, g-3_-1, g-3_-2,
    g-3_-3, g-2_-4, g-1_-4, g0_-4]
  segments:
  - [0, 5]
  - [5, 18]
  landmarks: [door1, door3]
- id: office-floor-s8-d19
  text: turn left, go through the door.
  start: {x: 35.0, y: 1.0, theta: 1.570796}
  path: [g23_-9, g22_-9, g21_-9, g20_-9, g20_-8, g20_-7, g20_-6, g20_-5, g20_-4, g21_-3, g22_-2, g22_-1, g22_0]
  segments:
  - [0, 3]
  - [3, 12]
  landmarks: [null, door5]
- id: office-floor-s8-d20
  text: walk towards the tank, walk to the elevator, go through the door near the fridge.
  start: {x: 25.0, y: 17.0, theta: 1.570796}
  path: [g13_7, g13_6, g13_5, g13_4, g13_3, g13_2, g14_1, g14_0, g13_0, g12_0, g11_0, g10_0, g9_0, g9_1, g9_2, g9_3, g9_4,
    g9_5, g9_6, g9_7, g9_6, g9_5, g9_4, g9_3, g9_2, g9_1, g9_0, g9_-1, g9_-2, g9_-3, g9_-4, g9_-5, g9_-6, g9_-7, g9_-8, g9_-7,
    g9_-6, g9_-5, g9_-4, g9_-3, g9_-2, g8_-1, g7_-1, g6_-1, g5_-1, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_-1, g-3_-1,
    g-4_-1, g-5_-1, g-6_-1, g-6_-2, g-6_-3]
  segments:
  - [0, 19]
  - [19, 34]
  - [34, 57]
  landmarks: [tank1, elevator1, door2]
- id: office-floor-s8-d21
  text: turn right, go through the door.
  start: {x: 22.0, y: 3.0, theta: 0.0}
  path: [g10_-7, g10_-8, g10_-9, g10_-10, g11_-10, g12_-10, g13_-10, g14_-9, g15_-8, g16_-8, g17_-8]
  segments:
  - [0, 3]
  - [3, 10]
  landmarks: [null, door4]
- id: office-floor-s8-d22
  text: turn left, turn right to the whiteboard, go through the door near the staircase, go to the phone, head to the tank.
  start: {x: 16.0, y: 4.0, theta: 3.141593}
  path: [g4_-6, g4_-7, g4_-8, g3_-8, g2_-7, g1_-6, g0_-5, g-1_-4, g-2_-4, g-2_-3, g-2_-2, g-2_-1, g-2_0, g-3_1, g-3_0, g-3_-1,
    g-3_-2, g-3_-3, g-2_-4, g-1_-4, g0_-4, g-1_-4, g-2_-4, g-2_-3, g-2_-2, g-2_-1, g-1_-1, g0_-1, g1_-1, g2_-1, g3_-1, g4_-1,
    g5_-1, g6_-1, g7_-1, g8_-1, g8_-2, g8_-3, g8_-4, g8_-5, g8_-6, g8_-7, g8_-8, g9_-9, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4,
    g9_-3, g9_-2, g9_-1, g9_0, g9_1, g9_2, g9_3, g9_4, g9_5, g9_6, g9_7]
  segments:
  - [0, 2]
  - [2, 13]
  - [13, 20]
  - [20, 43]
  - [43, 59]
  landmarks: [null, whiteboard2, door3, phone1, tank1]
- id: office-floor-s8-d23
  text: turn left towards the whiteboard.
  start: {x: 7.0, y: 16.0, theta: -1.570796}
  path: [g-5_6, g-4_6, g-3_6, g-3_5, g-3_4, g-3_3, g-3_2, g-3_1]
  segments:
  - [0, 7]
  landmarks: [whiteboard2]
- id: office-floor-s8-d24
  text: walk past the elevator, go to the bathroom.
  start: {x: 33.0, y: 13.0, theta: 3.141593}
  path: [g21_3, g20_3, g19_3, g18_2, g17_2, g17_1, g16_0, g15_0, g14_0, g13_0, g12_0, g11_0, g10_0, g9_-1, g9_-2, g9_-3, g9_-4,
    g9_-5, g9_-6, g9_-7, g9_-8, g9_-9, g9_-10, g9_-9, g9_-8, g9_-7, g9_-6, g9_-5, g9_-4, g9_-3, g9_-2, g9_-1, g10_-1, g11_-1,
    g12_-1, g13_-1, g14_0, g14_1]
  segments:
  - [0, 22]
  - [22, 37]
  landmarks: [elevator1, room10]
