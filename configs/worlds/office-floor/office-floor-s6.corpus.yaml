world: office-floor-s6.yaml
directions:
- id: office-floor-s6-d1
  text: walk to the stair, go through the door near the mailbox.
  start: {x: 15.0, y: 5.0, theta: 3.141593}
  path: [g0_-4, g0_-3, g1_-3, g2_-3, g3_-3, g4_-3, g5_-3, g6_-3, g7_-2, g6_-2, g5_-2, g4_-2, g3_-2, g2_-2, g1_-2, g0_-2, g0_-1,
    g0_0, g0_1, g0_2, g-1_3, g-2_3, g-3_3]
  segments:
  - [0, 8]
  - [8, 22]
  landmarks: [stairs1, door7]
- id: office-floor-s6-d2
  text: turn right to the microwave, go into the conference room, go towards the whiteboard.
  start: {x: 19.0, y: 16.0, theta: -1.570796}
  path: [g4_7, g3_7, g2_7, g1_7, g0_7, g-1_7, g-2_7, g-3_7, g-4_7, g-5_7, g-6_7, g-7_7, g-8_7, g-9_7, g-10_7, g-11_7, g-11_8,
    g-11_9, g-11_10, g-10_11, g-9_12, g-9_11, g-9_10, g-10_9, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-5_7, g-4_7,
    g-3_7, g-2_7, g-1_7, g0_8, g0_9, g0_10, g0_11, g1_11, g2_11, g3_11, g4_11]
  segments:
  - [0, 20]
  - [20, 40]
  - [40, 43]
  landmarks: [microwave1, room12, whiteboard5]
- id: office-floor-s6-d3
  text: walk towards the trash, walk to the table.
  start: {x: 1.0, y: 8.0, theta: 3.141593}
  path: [g-14_-1, g-14_-2, g-13_-2, g-12_-2, g-11_-2, g-10_-2, g-9_-2, g-8_-3, g-9_-3, g-10_-3, g-10_-4, g-11_-5, g-12_-6,
    g-13_-7, g-14_-7, g-15_-8]
  segments:
  - [0, 7]
  - [7, 15]
  landmarks: [trash_can1, table1]
- id: office-floor-s6-d4
  text: walk into the lounge.
  start: {x: 25.0, y: 4.0, theta: -1.570796}
  path: [g10_-5, g10_-4, g9_-3, g8_-3, g7_-3, g6_-3, g5_-3, g4_-3, g3_-2, g2_-2, g1_-2, g0_-2, g0_-1, g0_0, g0_1, g0_2, g-1_3,
    g-2_3]
  segments:
  - [0, 17]
  landmarks: [room7]
- id: office-floor-s6-d5
  text: turn left to the stair.
  start: {x: 17.0, y: 2.0, theta: -1.570796}
  path: [g2_-7, g3_-7, g4_-7, g5_-7, g6_-7, g7_-7, g8_-6, g9_-6, g9_-5, g9_-4, g9_-3, g8_-3, g7_-2]
  segments:
  - [0, 12]
  landmarks: [stairs1]
- id: office-floor-s6-d6
  text: walk into the bathroom, turn right, walk towards the door after the mailbox.
  start: {x: 6.0, y: 15.0, theta: 1.570796}
  path: [g-9_6, g-8_6, g-7_6, g-6_6, g-5_6, g-4_6, g-3_6, g-2_6, g-1_6, g0_6, g1_6, g2_6, g3_6, g4_6, g5_6, g6_6, g7_6, g8_7,
    g8_8, g9_8, g10_8, g11_8, g10_8, g9_8, g8_8, g8_7, g7_7, g6_7, g5_7, g4_7, g3_7, g2_7, g1_7, g0_6, g0_5, g-1_4, g-1_3]
  segments:
  - [0, 18]
  - [18, 21]
  - [21, 36]
  landmarks: [room13, null, door7]
- id: office-floor-s6-d7
  text: walk to the refrigerator, walk into the bathroom, go to the conference room, walk towards the phone.
  start: {x: 17.0, y: 6.0, theta: 3.141593}
  path: [g2_-3, g1_-3, g0_-2, g0_-1, g0_0, g0_1, g0_2, g0_3, g-1_4, g-1_5, g-1_6, g-2_6, g-3_6, g-4_6, g-5_6, g-6_6, g-7_7,
    g-8_7, g-9_7, g-10_7, g-11_7, g-11_8, g-10_8, g-9_8, g-10_8, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-5_7,
    g-4_7, g-3_7, g-2_7, g-1_7, g0_7, g1_7, g2_7, g3_7, g4_7, g5_7, g6_7, g7_7, g8_7, g8_8, g8_7, g7_7, g6_7, g5_7, g4_7,
    g3_7, g2_7, g1_7, g0_7, g0_8, g0_9, g0_10, g0_11, g1_11, g0_11, g0_10, g0_9]
  segments:
  - [0, 23]
  - [23, 46]
  - [46, 60]
  - [60, 63]
  landmarks: [refrigerator1, room13, room12, phone1]
- id: office-floor-s6-d8
  text: go to the intersection, go through the door.
  start: {x: 23.0, y: 20.0, theta: 1.570796}
  path: [g8_11, g8_10, g8_9, g8_8, g8_7, g9_6, g8_7, g8_8, g8_9]
  segments:
  - [0, 5]
  - [5, 8]
  landmarks: [intersection7, door13]
- id: office-floor-s6-d9
  text: go straight towards the mailbox, go through the door.
  start: {x: 23.0, y: 18.0, theta: -1.570796}
  path: [g8_9, g8_8, g8_7, g7_7, g6_7, g5_7, g4_7, g3_7, g2_7, g1_7, g0_6, g0_5, g-1_4, g-1_3, g-2_3, g-3_3]
  segments:
  - [0, 12]
  - [12, 15]
  landmarks: [mailbox1, door7]
- id: office-floor-s6-d10
  text: go to the door that is after the phone.
  start: {x: 11.0, y: 11.0, theta: 3.141593}
  path: [g-4_2, g-3_2, g-2_3, g-1_3, g-1_4, g-1_5, g-1_6, g-1_7, g0_8, g0_9, g0_10, g0_11]
  segments:
  - [0, 11]
  landmarks: [door12]
- id: office-floor-s6-d11
  text: head to the door that is after the phone, go to the lounge, go to the kitchen.
  start: {x: 23.0, y: 12.0, theta: 3.141593}
  path: [g8_3, g7_4, g6_5, g6_6, g5_6, g4_6, g3_7, g2_7, g1_7, g0_7, g0_8, g0_9, g0_10, g0_11, g0_10, g0_9, g0_8, g0_7, g0_6,
    g0_5, g0_4, g-1_3, g-2_3, g-1_3, g-1_4, g-1_5, g-1_6, g-2_6, g-3_6, g-4_6, g-5_6, g-6_6, g-7_6, g-8_6, g-9_6, g-10_6,
    g-11_7, g-11_8]
  segments:
  - [0, 13]
  - [13, 22]
  - [22, 37]
  landmarks: [door12, room7, room10]
- id: office-floor-s6-d12
  text: go through the door, walk to the desk.
  start: {x: 0.0, y: 15.0, theta: 1.570796}
  path: [g-15_6, g-14_6, g-13_6, g-12_6, g-11_7, g-11_8, g-11_9, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-6_8,
    g-6_9, g-6_10, g-6_11, g-5_12]
  segments:
  - [0, 6]
  - [6, 18]
  landmarks: [door10, desk7]
- id: office-floor-s6-d13
  text: go to the water fountain.
  start: {x: 11.0, y: 6.0, theta: 0.0}
  path: [g-4_-3, g-5_-3, g-6_-3, g-7_-3, g-8_-2]
  segments:
  - [0, 4]
  landmarks: [water_fountain1]
- id: office-floor-s6-d14
  text: go through the door, turn right, go to the door after the phone, go towards the fridge.
  start: {x: 0.0, y: 16.0, theta: -1.570796}
  path: [g-15_7, g-14_7, g-13_7, g-12_7, g-11_7, g-11_8, g-11_9, g-10_9, g-9_9, g-10_9, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7,
    g-7_7, g-6_7, g-5_7, g-4_7, g-3_7, g-2_7, g-1_7, g-1_8, g0_9, g0_10, g0_11, g0_10, g0_9, g0_8, g-1_7, g-2_7, g-3_7, g-4_7,
    g-5_7, g-6_7, g-7_7, g-8_7, g-9_7, g-10_7, g-11_7, g-11_8, g-10_8, g-9_8]
  segments:
  - [0, 6]
  - [6, 8]
  - [8, 25]
  - [25, 42]
  landmarks: [door10, null, door12, refrigerator1]
- id: office-floor-s6-d15
  text: go to the trash can, go to the lounge.
  start: {x: 13.0, y: 14.0, theta: 3.141593}
  path: [g-2_5, g-2_4, g-2_3, g-1_3, g-1_2, g-1_1, g-1_0, g-1_-1, g-1_-2, g-2_-2, g-1_-2, g-1_-1, g-1_0, g-1_1, g-1_2, g-1_3,
    g-2_3]
  segments:
  - [0, 9]
  - [9, 16]
  landmarks: [trash_can2, room7]
- id: office-floor-s6-d16
  text: continue past the trash, go straight to the phone.
  start: {x: 0.0, y: 0.0, theta: 0.0}
  path: [g-15_-9, g-14_-8, g-13_-7, g-12_-6, g-11_-5, g-10_-4, g-10_-3, g-9_-3, g-8_-3, g-7_-3, g-6_-3, g-5_-3, g-4_-3, g-3_-3,
    g-2_-3, g-1_-2, g-1_-1, g-1_0, g-1_1, g-1_2, g-1_3, g-1_4, g-1_5, g-1_6, g-1_7, g-1_8, g0_9]
  segments:
  - [0, 10]
  - [10, 26]
  landmarks: [trash_can1, phone1]
- id: office-floor-s6-d17
  text: go through the door, walk to the fountain, go to the sofa, go into the lab, turn right.
  start: {x: 33.0, y: 23.0, theta: -1.570796}
  path: [g18_14, g18_13, g18_12, g18_11, g17_10, g16_9, g15_8, g15_7, g15_6, g14_6, g13_6, g12_6, g11_6, g10_6, g10_5, g10_4,
    g10_3, g10_2, g10_1, g10_0, g10_-1, g9_-2, g8_-2, g7_-3, g8_-3, g9_-3, g10_-3, g11_-3, g10_-3, g10_-4, g10_-5, g10_-6,
    g10_-7, g11_-7, g11_-8, g11_-9]
  segments:
  - [0, 8]
  - [8, 23]
  - [23, 27]
  - [27, 33]
  - [33, 35]
  landmarks: [door14, water_fountain2, couch1, room4, null]
- id: office-floor-s6-d18
  text: go towards the fountain, go towards the desk, turn right.
  start: {x: 5.0, y: 1.0, theta: -1.570796}
  path: [g-10_-8, g-10_-7, g-10_-6, g-10_-5, g-10_-4, g-10_-3, g-9_-3, g-8_-2, g-9_-2, g-9_-1, g-10_-1, g-10_0, g-10_1, g-10_2]
  segments:
  - [0, 7]
  - [7, 10]
  - [10, 13]
  landmarks: [water_fountain1, desk4, null]
- id: office-floor-s6-d19
  text: head to the mailbox.
  start: {x: 27.0, y: 4.0, theta: 3.141593}
  path: [g12_-5, g12_-6, g11_-7, g10_-7, g10_-6, g10_-5, g10_-4, g9_-3, g8_-3, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3,
    g0_-2, g0_-1, g0_0, g0_1, g0_2, g0_3, g-1_4]
  segments:
  - [0, 22]
  landmarks: [mailbox1]
- id: office-floor-s6-d20
  text: go to the water fountain, go through the door near the mailbox, go to the mailbox.
  start: {x: 27.0, y: 22.0, theta: 1.570796}
  path: [g12_13, g12_12, g12_11, g13_10, g14_9, g15_8, g15_7, g14_7, g13_7, g12_7, g11_7, g10_6, g10_5, g10_4, g10_3, g10_2,
    g10_1, g10_0, g10_-1, g9_-2, g8_-2, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-2, g-1_-1, g-1_0, g-1_1, g-1_2,
    g-1_3, g-2_3, g-3_3, g-2_3, g-1_3, g-1_4]
  segments:
  - [0, 21]
  - [21, 35]
  - [35, 38]
  landmarks: [water_fountain2, door7, mailbox1]
- id: office-floor-s6-d21
  text: go into the lounge, walk towards the stair.
  start: {x: 20.0, y: 5.0, theta: 0.0}
  path: [g5_-4, g6_-4, g7_-5, g8_-6, g9_-6, g9_-5, g9_-4, g9_-3, g8_-3, g7_-3, g6_-3, g5_-3, g4_-3, g3_-3, g2_-3, g1_-3, g0_-2,
    g0_-1, g0_0, g0_1, g0_2, g-1_3, g-2_3, g-1_3, g-1_2, g-1_1, g-1_0, g-1_-1, g0_-2, g1_-2, g2_-2, g3_-2, g4_-2, g5_-2, g6_-2,
    g7_-2]
  segments:
  - [0, 22]
  - [22, 35]
  landmarks: [room7, stairs1]
- id: office-floor-s6-d22
  text: turn right to the cabinet, go towards the phone, go to the kitchen, turn left.
  start: {x: 19.0, y: 8.0, theta: 1.570796}
  path: [g4_-1, g5_-1, g6_-1, g7_-1, g8_0, g8_1, g8_2, g8_3, g7_4, g6_5, g6_6, g5_6, g4_6, g3_6, g2_6, g1_6, g0_7, g0_8, g0_9,
    g0_8, g-1_7, g-2_7, g-3_7, g-4_7, g-5_7, g-6_7, g-7_7, g-8_7, g-9_7, g-10_7, g-11_7, g-11_8, g-12_8, g-13_8, g-14_8, g-15_8]
  segments:
  - [0, 4]
  - [4, 18]
  - [18, 31]
  - [31, 35]
  landmarks: [cabinet8, phone1, room10, null]
- id: office-floor-s6-d23
  text: go through the door, go to the fridge, go through the door, walk to the table.
  start: {x: 10.0, y: 12.0, theta: 3.141593}
  path: [g-5_3, g-4_3, g-3_3, g-2_3, g-1_3, g0_3, g0_4, g0_5, g-1_6, g-2_6, g-3_6, g-4_6, g-5_6, g-6_7, g-7_7, g-8_7, g-9_7,
    g-10_7, g-11_7, g-11_8, g-10_8, g-9_8, g-10_8, g-11_8, g-11_7, g-11_6, g-11_7, g-11_8, g-12_8, g-13_9, g-14_10]
  segments:
  - [0, 5]
  - [5, 21]
  - [21, 25]
  - [25, 30]
  landmarks: [door7, refrigerator1, door10, table4]
- id: office-floor-s6-d24
  text: go towards the desk, go to the conference room, turn left, head to the mailbox.
  start: {x: 3.0, y: 18.0, theta: 1.570796}
  path: [g-12_9, g-11_8, g-11_7, g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-6_8, g-6_9, g-6_10, g-6_11, g-5_12, g-5_11, g-5_10,
    g-5_9, g-6_8, g-6_7, g-5_7, g-4_7, g-3_7, g-2_7, g-1_7, g-1_8, g-1_9, g-1_10, g0_11, g1_11, g1_12, g1_13, g1_14, g1_13,
    g1_12, g1_11, g0_11, g0_10, g0_9, g0_8, g0_7, g0_6, g0_5, g-1_4]
  segments:
  - [0, 12]
  - [12, 27]
  - [27, 30]
  - [30, 41]
  landmarks: [desk7, room12, null, mailbox1]
