world: office-floor-s0.yaml
directions:
- id: office-floor-s0-d1
  text: go to the couch, head to the door that is after the trash can.
  start: {x: 14.0, y: 1.0, theta: 1.570796}
  path: [g4_-13, g4_-12, g4_-11, g4_-10, g4_-9, g4_-8, g4_-7, g4_-6, g4_-5, g4_-4, g4_-3, g4_-2, g4_-1, g4_0, g5_1, g5_0,
    g5_-1, g5_-2, g5_-3, g5_-4, g5_-5, g5_-6, g5_-7, g5_-8, g6_-8, g7_-8, g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g13_-9]
  segments:
  - [0, 14]
  - [14, 31]
  landmarks: [couch1, door4]
- id: office-floor-s0-d2
  text: walk into the lab, head to the phone, go to the mailbox, go past the stair, walk to the refrigerator.
  start: {x: 36.0, y: 7.0, theta: 3.141593}
  path: [g26_-7, g26_-8, g25_-8, g24_-8, g23_-8, g22_-8, g21_-9, g21_-10, g21_-9, g20_-9, g19_-9, g18_-9, g17_-9, g16_-9,
    g15_-9, g14_-9, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g4_-9, g3_-9, g2_-9, g1_-9, g0_-9,
    g-1_-9, g-2_-8, g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8, g4_-9, g4_-10, g5_-11, g5_-12, g5_-13, g5_-14, g5_-13, g5_-12, g5_-11,
    g5_-10, g5_-9, g5_-8, g5_-7, g5_-6, g5_-5, g5_-4, g5_-3, g5_-4, g5_-5, g5_-6, g5_-7, g5_-8, g5_-9, g5_-10, g5_-11, g6_-11,
    g7_-11, g8_-11, g9_-11, g10_-11, g11_-10]
  segments:
  - [0, 7]
  - [7, 31]
  - [31, 42]
  - [42, 53]
  - [53, 67]
  landmarks: [room5, phone1, mailbox1, stairs1, refrigerator1]
- id: office-floor-s0-d3
  text: go towards the fountain, walk to the door that is after the elevator.
  start: {x: 24.0, y: 15.0, theta: 3.141593}
  path: [g14_1, g14_2, g14_3, g15_4, g16_5, g17_6, g18_7, g19_7, g20_6, g20_5, g20_4, g20_3, g20_2, g20_1, g19_0, g18_0, g17_-1,
    g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1]
  segments:
  - [0, 8]
  - [8, 22]
  landmarks: [water_fountain1, door11]
- id: office-floor-s0-d4
  text: go straight past the phone, walk towards the door after the trash, go past the staircase, go towards the trash, walk
    towards the refrigerator.
  start: {x: 6.0, y: 3.0, theta: 3.141593}
  path: [g-4_-11, g-5_-11, g-6_-11, g-7_-11, g-8_-11, g-9_-10, g-9_-9, g-8_-9, g-7_-8, g-6_-8, g-5_-8, g-4_-8, g-3_-8, g-2_-8,
    g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8, g4_-8, g5_-8, g6_-8, g7_-8, g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g13_-9, g12_-9,
    g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-8, g5_-7, g5_-6, g5_-5, g5_-4, g5_-5, g5_-6, g5_-7, g5_-8, g6_-8, g7_-8,
    g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g5_-10, g5_-11, g6_-11, g7_-11,
    g8_-11, g9_-11, g10_-11, g11_-10]
  segments:
  - [0, 16]
  - [16, 28]
  - [28, 40]
  - [40, 51]
  - [51, 66]
  landmarks: [phone1, door4, stairs1, trash_can1, refrigerator1]
- id: office-floor-s0-d5
  text: go to the lab, turn right, turn left, turn left.
  start: {x: 21.0, y: 3.0, theta: 1.570796}
  path: [g11_-11, g10_-11, g9_-11, g8_-11, g7_-11, g6_-11, g5_-11, g5_-10, g5_-9, g6_-9, g7_-9, g8_-9, g9_-9, g10_-9, g11_-9,
    g12_-9, g13_-9, g14_-9, g15_-9, g16_-9, g17_-9, g18_-9, g19_-9, g20_-9, g21_-9, g21_-10, g20_-10, g19_-10, g19_-11, g19_-12,
    g19_-13, g19_-14, g20_-14, g21_-14]
  segments:
  - [0, 25]
  - [25, 27]
  - [27, 31]
  - [31, 33]
  landmarks: [room5, null, null, null]
- id: office-floor-s0-d6
  text: turn left, go through the door, turn left, walk past the fountain.
  start: {x: 26.0, y: 24.0, theta: 3.141593}
  path: [g16_10, g16_9, g16_8, g16_7, g17_7, g18_7, g19_7, g20_7, g20_8, g20_9, g20_8, g20_7, g20_6, g20_5, g20_4, g20_3]
  segments:
  - [0, 3]
  - [3, 7]
  - [7, 9]
  - [9, 15]
  landmarks: [null, door18, null, water_fountain1]
- id: office-floor-s0-d7
  text: go through the door, turn right.
  start: {x: 35.0, y: 16.0, theta: 3.141593}
  path: [g25_2, g24_2, g23_3, g22_4, g21_5, g20_5, g19_5, g19_6, g19_7, g19_8]
  segments:
  - [0, 6]
  - [6, 9]
  landmarks: [door19, null]
- id: office-floor-s0-d8
  text: go straight to the table.
  start: {x: 15.0, y: 6.0, theta: -1.570796}
  path: [g5_-8, g5_-9, g5_-10, g5_-11, g6_-11, g7_-11, g8_-11, g9_-12]
  segments:
  - [0, 7]
  landmarks: [table1]
- id: office-floor-s0-d9
  text: head to the cabinet, go to the door that is after the phone, go to the couch.
  start: {x: 24.0, y: 2.0, theta: -1.570796}
  path: [g14_-12, g15_-12, g16_-12, g17_-12, g18_-11, g17_-11, g16_-11, g15_-11, g14_-11, g13_-10, g13_-9, g12_-9, g11_-9,
    g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g4_-9, g3_-9, g2_-9, g1_-9, g0_-9, g-1_-9, g-2_-8, g-3_-8, g-4_-8, g-3_-8,
    g-2_-8, g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8, g4_-8, g4_-7, g4_-6, g4_-5, g4_-4, g4_-3, g4_-2, g4_-1, g4_0, g5_1]
  segments:
  - [0, 4]
  - [4, 27]
  - [27, 44]
  landmarks: [cabinet4, door8, couch1]
- id: office-floor-s0-d10
  text: go through the door, go to the trashcan, go to the door after the phone.
  start: {x: 2.0, y: 0.0, theta: 3.141593}
  path: [g-8_-14, g-8_-13, g-8_-12, g-8_-11, g-9_-10, g-9_-9, g-9_-8, g-8_-8, g-7_-8, g-6_-8, g-5_-8, g-4_-8, g-3_-8, g-2_-8,
    g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8, g4_-8, g5_-8, g6_-8, g7_-8, g8_-8, g9_-8, g10_-8, g11_-8, g12_-9, g11_-9, g10_-9,
    g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g4_-9, g3_-9, g2_-9, g1_-9, g0_-9, g-1_-9, g-2_-8, g-3_-8, g-4_-8]
  segments:
  - [0, 6]
  - [6, 27]
  - [27, 43]
  landmarks: [door1, trash_can1, door8]
- id: office-floor-s0-d11
  text: go into the lounge, go towards the mailbox, go to the office.
  start: {x: 18.0, y: 5.0, theta: 0.0}
  path: [g8_-9, g7_-9, g6_-9, g5_-8, g5_-7, g5_-6, g5_-5, g5_-4, g4_-3, g4_-2, g4_-1, g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1,
    g-2_0, g-2_1, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_0, g4_-1, g4_-2, g4_-3, g4_-4, g4_-5, g4_-6, g4_-7, g4_-8, g4_-9, g4_-10,
    g4_-11, g4_-12, g4_-13, g5_-14, g5_-13, g4_-12, g3_-12]
  segments:
  - [0, 17]
  - [17, 37]
  - [37, 40]
  landmarks: [room15, mailbox1, room2]
- id: office-floor-s0-d12
  text: go through the door, walk into the office, go to the bathroom, turn right.
  start: {x: 27.0, y: 22.0, theta: 0.0}
  path: [g17_8, g18_7, g19_7, g20_7, g20_6, g20_5, g21_5, g20_5, g20_6, g19_7, g18_7, g18_8, g18_9]
  segments:
  - [0, 3]
  - [3, 6]
  - [6, 10]
  - [10, 12]
  landmarks: [door18, room19, room18, null]
- id: office-floor-s0-d13
  text: go into the lounge.
  start: {x: 10.0, y: 24.0, theta: 0.0}
  path: [g0_10, g0_9, g0_8, g0_7, g1_6, g2_5, g3_4, g3_3, g4_3, g4_2, g4_1, g4_0, g3_0, g2_0, g1_0, g0_0, g-1_0, g-2_0, g-2_1]
  segments:
  - [0, 18]
  landmarks: [room15]
- id: office-floor-s0-d14
  text: go through the door.
  start: {x: 15.0, y: 23.0, theta: 3.141593}
  path: [g5_9, g5_8, g5_7, g5_6, g5_5, g6_5, g7_5]
  segments:
  - [0, 6]
  landmarks: [door17]
- id: office-floor-s0-d15
  text: head to the intersection, go to the conference room, go to the elevator, head to the desk.
  start: {x: 30.0, y: 17.0, theta: 3.141593}
  path: [g20_3, g20_2, g20_1, g20_0, g19_-1, g18_-1, g17_-1, g16_-1, g15_-1, g14_-1, g13_-1, g12_-1, g11_-1, g10_-1, g9_-1,
    g8_-1, g7_-1, g6_-1, g5_0, g5_1, g5_2, g5_3, g5_4, g5_5, g6_5, g5_5, g5_4, g5_3, g5_2, g5_1, g5_0, g6_0, g7_0, g8_0, g9_0,
    g10_0, g11_0, g12_0, g13_0, g14_-1, g13_-1, g12_-1, g11_-1, g11_-2, g11_-3, g11_-4, g11_-5, g12_-6]
  segments:
  - [0, 4]
  - [4, 24]
  - [24, 39]
  - [39, 47]
  landmarks: [intersection5, room17, elevator1, desk8]
- id: office-floor-s0-d16
  text: go towards the fridge, go through the door near the phone, go to the kitchen, walk into the lounge, head to the door
    that is after the trash.
  start: {x: 26.0, y: 1.0, theta: 0.0}
  path: [g16_-13, g15_-12, g14_-11, g13_-10, g13_-9, g12_-9, g11_-9, g10_-9, g9_-9, g8_-9, g7_-9, g6_-9, g5_-9, g5_-10, g5_-11,
    g6_-11, g7_-11, g8_-11, g9_-11, g10_-11, g11_-10, g10_-10, g9_-10, g8_-10, g7_-10, g6_-11, g5_-11, g5_-10, g4_-9, g3_-9,
    g2_-9, g1_-9, g0_-9, g-1_-9, g-2_-9, g-3_-9, g-4_-8, g-4_-7, g-4_-6, g-4_-7, g-4_-8, g-3_-8, g-2_-8, g-1_-8, g0_-8, g1_-8,
    g2_-8, g3_-8, g4_-9, g4_-10, g5_-11, g6_-11, g5_-11, g5_-10, g5_-9, g5_-8, g5_-7, g5_-6, g5_-5, g5_-4, g5_-3, g5_-2, g4_-1,
    g3_-1, g2_-1, g1_-1, g0_-1, g-1_-1, g-2_0, g-2_1, g-2_0, g-1_0, g0_0, g1_0, g2_0, g3_0, g4_-1, g5_-2, g5_-3, g5_-4, g5_-5,
    g5_-6, g5_-7, g5_-8, g6_-8, g7_-9, g8_-9, g9_-9, g10_-9, g11_-9, g12_-9, g13_-9]
  segments:
  - [0, 20]
  - [20, 38]
  - [38, 51]
  - [51, 69]
  - [69, 91]
  landmarks: [refrigerator1, door8, room3, room15, door4]
- id: office-floor-s0-d17
  text: walk past the table.
  start: {x: 4.0, y: 23.0, theta: 3.141593}
  path: [g-6_9, g-6_8, g-6_7, g-6_6, g-6_5, g-6_4, g-6_3, g-6_2, g-7_1, g-7_0, g-6_0, g-5_0, g-4_0, g-3_0, g-2_0, g-2_1, g-3_1,
    g-4_1, g-5_1]
  segments:
  - [0, 18]
  landmarks: [table4]
- id: office-floor-s0-d18
  text: go to the desk, walk towards the phone, walk towards the mailbox, go through the door near the microwave, head to
    the elevator.
  start: {x: 16.0, y: 20.0, theta: 0.0}
  path: [g6_6, g6_5, g5_5, g5_4, g4_3, g3_3, g2_3, g1_2, g2_2, g3_3, g4_3, g4_2, g4_1, g4_0, g4_-1, g4_-2, g4_-3, g4_-4, g4_-5,
    g4_-6, g4_-7, g4_-8, g3_-8, g2_-8, g1_-8, g0_-8, g-1_-8, g-2_-8, g-1_-8, g0_-8, g1_-8, g2_-8, g3_-8, g4_-9, g4_-10, g5_-11,
    g5_-12, g5_-13, g5_-14, g5_-13, g5_-12, g5_-11, g6_-11, g7_-11, g6_-11, g5_-11, g5_-10, g5_-9, g5_-8, g5_-7, g5_-6, g5_-5,
    g5_-4, g5_-3, g5_-2, g5_-1, g6_-1, g7_-1, g8_-1, g9_-1, g10_-1, g11_-1, g12_-1, g13_-1, g14_-1]
  segments:
  - [0, 7]
  - [7, 27]
  - [27, 38]
  - [38, 43]
  - [43, 64]
  landmarks: [desk12, phone1, mailbox1, door3, elevator1]
- id: office-floor-s0-d19
  text: go through the door, walk towards the intersection, head to the elevator.
  start: {x: 28.0, y: 24.0, theta: -1.570796}
  path: [g18_10, g18_9, g18_8, g18_7, g19_7, g20_7, g20_6, g20_5, g20_4, g20_3, g20_2, g20_1, g20_0, g19_-1, g18_-1, g17_-1,
    g16_-1, g15_-1, g14_-1]
  segments:
  - [0, 5]
  - [5, 13]
  - [13, 18]
  landmarks: [door18, intersection5, elevator1]
- id: office-floor-s0-d20
  text: turn right, walk towards the door after the water fountain, go towards the desk.
  start: {x: 35.0, y: 17.0, theta: -1.570796}
  path: [g25_3, g24_3, g23_3, g22_3, g22_4, g21_5, g20_5, g20_6, g19_7, g19_6, g20_5, g21_5, g22_5, g23_6, g24_7, g25_7, g26_8]
  segments:
  - [0, 3]
  - [3, 8]
  - [8, 16]
  landmarks: [null, door18, desk13]
- id: office-floor-s0-d21
  text: go to the mailbox, continue past the couch, head to the phone.
  start: {x: 8.0, y: 10.0, theta: -1.570796}
  path: [g-2_-4, g-2_-5, g-3_-6, g-4_-7, g-4_-8, g-3_-8, g-2_-9, g-1_-9, g0_-9, g1_-9, g2_-9, g3_-9, g4_-9, g4_-10, g4_-11,
    g4_-12, g4_-13, g5_-14, g5_-13, g5_-12, g5_-11, g5_-10, g5_-9, g5_-8, g5_-7, g5_-6, g5_-5, g5_-4, g5_-3, g5_-2, g5_-1,
    g5_0, g5_1, g5_2, g5_3, g5_4, g5_3, g5_2, g5_1, g5_0, g5_-1, g5_-2, g5_-3, g5_-4, g5_-5, g5_-6, g5_-7, g4_-8, g3_-8, g2_-8,
    g1_-8, g0_-8, g-1_-8, g-2_-8]
  segments:
  - [0, 17]
  - [17, 35]
  - [35, 53]
  landmarks: [mailbox1, couch1, phone1]
- id: office-floor-s0-d22
  text: walk past the trash.
  start: {x: 8.0, y: 4.0, theta: 0.0}
  path: [g-2_-10, g-1_-10, g0_-10, g1_-10, g2_-11, g3_-12, g4_-12, g4_-11, g4_-10, g5_-9, g6_-9, g7_-9, g8_-9, g9_-9, g10_-9,
    g11_-9, g12_-9, g13_-9, g14_-9]
  segments:
  - [0, 18]
  landmarks: [trash_can1]
- id: office-floor-s0-d23
  text: turn left, turn right, turn left.
  start: {x: 10.0, y: 19.0, theta: -1.570796}
  path: [g0_5, g1_5, g2_5, g3_5, g3_4, g3_3, g4_3, g5_3]
  segments:
  - [0, 3]
  - [3, 5]
  - [5, 7]
  landmarks: [null, null, null]
- id: office-floor-s0-d24
  text: turn left, turn left.
  start: {x: 31.0, y: 3.0, theta: 1.570796}
  path: [g21_-11, g20_-11, g19_-11, g19_-12, g19_-13, g19_-14]
  segments:
  - [0, 2]
  - [2, 5]
  landmarks: [null, null]
