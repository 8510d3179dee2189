world: office-floor-s2.yaml
directions:
- id: office-floor-s2-d1
  text: go to the kitchen, go to the trashcan.
  start: {x: 14.0, y: 13.0, theta: 0.0}
  path: [g3_2, g4_2, g5_2, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_1, g17_1, g18_1, g19_1,
    g20_1, g21_1, g22_1, g22_2, g22_1, g21_1, g20_1, g19_0]
  segments:
  - [0, 21]
  - [21, 25]
  landmarks: [room12, trash_can1]
- id: office-floor-s2-d2
  text: go through the door, walk past the tank, go straight towards the stair.
  start: {x: 2.0, y: 14.0, theta: 0.0}
  path: [g-9_3, g-8_4, g-7_5, g-6_6, g-5_7, g-4_8, g-3_9, g-2_9, g-1_9, g-1_8, g-1_7, g-1_6, g-1_5, g-1_4, g-1_3, g-1_2, g-1_1,
    g0_1, g1_1, g2_1, g3_1, g4_1, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1, g12_1, g13_1, g14_0, g14_-1, g14_-2, g14_-3,
    g14_-4, g14_-5, g14_-6, g14_-7, g15_-8]
  segments:
  - [0, 8]
  - [8, 22]
  - [22, 39]
  landmarks: [door8, tank1, stairs1]
- id: office-floor-s2-d3
  text: continue past the trash can.
  start: {x: 10.0, y: 8.0, theta: 0.0}
  path: [g-1_-3, g0_-2, g1_-1, g1_0, g2_0, g3_0, g4_0, g5_0, g6_0, g7_0, g8_0, g9_0, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0,
    g16_0, g17_0, g18_0, g19_0, g20_0, g21_0, g22_0]
  segments:
  - [0, 24]
  landmarks: [trash_can1]
- id: office-floor-s2-d4
  text: walk to the phone, walk towards the trashcan.
  start: {x: 31.0, y: 1.0, theta: 0.0}
  path: [g20_-10, g20_-9, g20_-8, g20_-7, g20_-6, g20_-5, g20_-4, g20_-3, g20_-2, g20_-1, g20_0, g19_0, g18_0, g17_0, g16_0,
    g15_1, g15_2, g15_3, g15_4, g15_5, g15_6, g15_7, g15_8, g14_9, g14_8, g14_7, g14_6, g14_5, g14_4, g14_3, g14_2, g15_1,
    g16_1, g17_1, g18_1, g19_0]
  segments:
  - [0, 23]
  - [23, 35]
  landmarks: [phone1, trash_can1]
- id: office-floor-s2-d5
  text: turn left, go through the door, go to the tank.
  start: {x: 9.0, y: 18.0, theta: 0.0}
  path: [g-2_7, g-2_8, g-2_9, g-2_10, g-2_9, g-3_9, g-4_9, g-3_9, g-2_9, g-2_8, g-2_7, g-2_6, g-2_5, g-2_4, g-2_3, g-2_2,
    g-1_1, g0_1, g1_1, g2_1]
  segments:
  - [0, 3]
  - [3, 6]
  - [6, 19]
  landmarks: [null, door8, tank1]
- id: office-floor-s2-d6
  text: walk towards the phone, go past the elevator, walk past the tank, walk towards the elevator.
  start: {x: 11.0, y: 12.0, theta: 3.141593}
  path: [g0_1, g1_1, g2_1, g3_1, g4_1, g5_1, g6_1, g7_1, g8_1, g9_1, g10_1, g11_1, g12_1, g13_1, g14_1, g14_2, g14_3, g14_4,
    g14_5, g14_6, g14_7, g14_8, g14_9, g14_8, g14_7, g14_6, g14_5, g14_4, g14_3, g14_2, g14_1, g13_1, g12_1, g11_1, g10_1,
    g9_1, g8_1, g7_1, g6_1, g5_1, g4_1, g3_1, g2_1, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_1, g-5_1, g-6_1, g-7_1, g-8_1, g-9_1,
    g-10_1, g-11_1]
  segments:
  - [0, 22]
  - [22, 30]
  - [30, 45]
  - [45, 55]
  landmarks: [phone1, elevator1, tank1, elevator2]
- id: office-floor-s2-d7
  text: turn left towards the photocopier, go through the door, turn right, go straight towards the tank, walk into the lounge.
  start: {x: 1.0, y: 0.0, theta: 0.0}
  path: [g-10_-11, g-10_-10, g-10_-9, g-10_-8, g-10_-7, g-10_-6, g-10_-5, g-9_-4, g-9_-3, g-9_-2, g-10_-1, g-10_0, g-10_1,
    g-9_1, g-8_1, g-7_1, g-6_1, g-5_1, g-4_1, g-3_1, g-2_1, g-1_1, g0_1, g1_1, g2_1, g3_1, g4_1, g5_1, g6_1, g7_1, g8_1, g9_1,
    g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_1, g17_1, g18_1, g19_1, g20_1, g21_1, g22_1, g23_1, g24_1, g25_0, g25_-1]
  segments:
  - [0, 7]
  - [7, 12]
  - [12, 16]
  - [16, 24]
  - [24, 48]
  landmarks: [copier2, door1, null, tank1, room7]
- id: office-floor-s2-d8
  text: turn left, walk towards the mailbox.
  start: {x: 30.0, y: 5.0, theta: 3.141593}
  path: [g19_-6, g19_-7, g19_-8, g19_-9, g19_-10, g19_-9, g19_-8, g19_-7, g19_-6, g19_-5, g19_-4, g19_-3, g19_-2, g20_-1,
    g20_0, g21_0, g22_0, g23_1]
  segments:
  - [0, 4]
  - [4, 17]
  landmarks: [null, mailbox1]
- id: office-floor-s2-d9
  text: go towards the phone, head to the stairs, go towards the door after the trashcan.
  start: {x: 32.0, y: 14.0, theta: 3.141593}
  path: [g21_3, g22_2, g22_1, g21_1, g20_1, g19_1, g18_1, g17_1, g16_1, g15_1, g15_2, g15_3, g15_4, g15_5, g15_6, g15_7, g15_8,
    g14_9, g14_8, g14_7, g14_6, g14_5, g14_4, g14_3, g14_2, g14_1, g14_0, g14_-1, g14_-2, g14_-3, g14_-4, g14_-5, g14_-6,
    g14_-7, g15_-8, g15_-7, g15_-6, g15_-5, g15_-4, g15_-3, g15_-2, g15_-1, g15_0, g16_0, g17_0, g18_0, g19_0, g20_0]
  segments:
  - [0, 17]
  - [17, 34]
  - [34, 47]
  landmarks: [phone1, stairs1, door6]
- id: office-floor-s2-d10
  text: turn left to the mailbox, go through the door, go to the trash can.
  start: {x: 32.0, y: 20.0, theta: 3.141593}
  path: [g21_9, g21_8, g21_7, g21_6, g21_5, g21_4, g21_3, g22_2, g22_1, g23_1, g22_1, g22_2, g22_3, g22_2, g22_1, g21_1, g20_1,
    g19_0]
  segments:
  - [0, 9]
  - [9, 12]
  - [12, 17]
  landmarks: [mailbox1, door12, trash_can1]
- id: office-floor-s2-d11
  text: go through the door, walk towards the trash, continue past the stairs, walk into the kitchen, go towards the elevator.
  start: {x: 24.0, y: 7.0, theta: 3.141593}
  path: [g13_-4, g13_-5, g14_-5, g15_-5, g15_-4, g15_-3, g15_-2, g15_-1, g15_0, g16_0, g17_0, g18_0, g19_0, g18_0, g17_0,
    g16_0, g15_0, g15_-1, g15_-2, g15_-3, g15_-4, g15_-5, g15_-6, g15_-7, g15_-8, g15_-9, g15_-10, g15_-11, g15_-10, g15_-9,
    g15_-8, g15_-7, g15_-6, g15_-5, g15_-4, g15_-3, g15_-2, g15_-1, g15_0, g16_0, g17_0, g18_0, g19_0, g20_0, g21_0, g22_1,
    g22_2, g22_1, g21_1, g20_1, g19_1, g18_1, g17_1, g16_1, g15_1, g15_2, g14_3]
  segments:
  - [0, 3]
  - [3, 12]
  - [12, 27]
  - [27, 46]
  - [46, 56]
  landmarks: [door5, trash_can1, stairs1, room12, elevator1]
- id: office-floor-s2-d12
  text: go through the door.
  start: {x: 3.0, y: 1.0, theta: 1.570796}
  path: [g-8_-10, g-8_-9, g-8_-8, g-8_-7, g-8_-6, g-8_-5, g-8_-4, g-9_-3, g-10_-2, g-10_-1, g-10_0, g-10_1]
  segments:
  - [0, 11]
  landmarks: [door1]
- id: office-floor-s2-d13
  text: go towards the desk, turn right, go towards the photocopier.
  start: {x: 33.0, y: 1.0, theta: 1.570796}
  path: [g22_-10, g22_-9, g21_-8, g20_-7, g19_-6, g18_-5, g17_-4, g16_-3, g17_-2, g18_-1, g19_-1, g20_-1, g20_0, g19_0, g18_0,
    g17_0, g16_0, g15_1, g15_2, g15_3, g15_4, g15_5, g15_6, g14_7]
  segments:
  - [0, 7]
  - [7, 9]
  - [9, 23]
  landmarks: [desk3, null, copier1]
- id: office-floor-s2-d14
  text: go straight towards the whiteboard.
  start: {x: 36.0, y: 21.0, theta: -1.570796}
  path: [g25_10, g25_9, g25_8, g25_7, g25_6, g25_5, g25_4, g25_3, g26_2, g26_1, g25_1, g24_1, g23_1, g22_1, g21_0]
  segments:
  - [0, 14]
  landmarks: [whiteboard2]
- id: office-floor-s2-d15
  text: walk to the microwave, walk to the refrigerator.
  start: {x: 31.0, y: 5.0, theta: 3.141593}
  path: [g20_-6, g20_-5, g20_-4, g20_-3, g20_-2, g20_-1, g20_0, g21_0, g22_1, g22_2, g22_3, g22_4, g22_5, g22_6, g21_7, g20_8,
    g20_7, g20_6, g21_5]
  segments:
  - [0, 15]
  - [15, 18]
  landmarks: [microwave1, refrigerator1]
- id: office-floor-s2-d16
  text: go straight towards the stair, head to the microwave.
  start: {x: 33.0, y: 12.0, theta: 3.141593}
  path: [g22_1, g21_1, g20_1, g19_1, g18_1, g17_1, g16_1, g15_0, g15_-1, g15_-2, g15_-3, g15_-4, g15_-5, g15_-6, g15_-7, g15_-8,
    g15_-7, g15_-6, g15_-5, g15_-4, g15_-3, g15_-2, g15_-1, g15_0, g16_0, g17_0, g18_0, g19_0, g20_0, g21_0, g22_1, g22_2,
    g22_3, g22_4, g22_5, g22_6, g21_7, g20_8]
  segments:
  - [0, 15]
  - [15, 37]
  landmarks: [stairs1, microwave1]
- id: office-floor-s2-d17
  text: turn left towards the elevator, turn right to the whiteboard, walk to the fridge.
  start: {x: 25.0, y: 5.0, theta: 0.0}
  path: [g14_-6, g14_-5, g14_-4, g14_-3, g14_-2, g14_-1, g14_0, g14_1, g14_2, g14_3, g15_4, g16_4, g16_5, g17_6, g17_5, g16_4,
    g15_4, g15_3, g15_2, g15_1, g16_1, g17_1, g18_1, g19_1, g20_1, g21_1, g22_1, g22_2, g22_3, g22_4, g21_5]
  segments:
  - [0, 9]
  - [9, 13]
  - [13, 30]
  landmarks: [elevator1, whiteboard6, refrigerator1]
- id: office-floor-s2-d18
  text: walk to the trashcan, go towards the mailbox.
  start: {x: 10.0, y: 8.0, theta: -1.570796}
  path: [g-1_-3, g0_-2, g1_-1, g1_0, g2_0, g3_0, g4_0, g5_0, g6_0, g7_0, g8_0, g9_0, g10_0, g11_0, g12_0, g13_0, g14_0, g15_0,
    g16_0, g17_0, g18_0, g19_0, g20_0, g21_0, g22_0, g23_1]
  segments:
  - [0, 21]
  - [21, 25]
  landmarks: [trash_can1, mailbox1]
- id: office-floor-s2-d19
  text: walk straight to the tank, go through the door, walk towards the phone, go through the door.
  start: {x: 21.0, y: 5.0, theta: 0.0}
  path: [g10_-6, g11_-6, g12_-6, g13_-5, g14_-5, g14_-4, g14_-3, g14_-2, g14_-1, g14_0, g13_0, g12_0, g11_0, g10_0, g9_0,
    g8_0, g7_0, g6_0, g5_0, g4_0, g3_0, g2_1, g1_0, g1_-1, g1_-2, g1_-1, g1_0, g2_0, g3_0, g4_0, g5_0, g6_0, g7_0, g8_0, g9_0,
    g10_0, g11_0, g12_0, g13_0, g14_1, g14_2, g14_3, g14_4, g14_5, g14_6, g14_7, g14_8, g14_9, g14_8, g14_7, g14_6, g14_5,
    g15_4, g16_4, g17_4]
  segments:
  - [0, 21]
  - [21, 24]
  - [24, 47]
  - [47, 54]
  landmarks: [tank1, door3, phone1, door11]
- id: office-floor-s2-d20
  text: go to the copier, walk towards the microwave, go through the door.
  start: {x: 21.0, y: 0.0, theta: 1.570796}
  path: [g10_-11, g10_-10, g10_-9, g10_-8, g11_-7, g12_-6, g13_-5, g14_-5, g14_-4, g14_-3, g14_-2, g14_-1, g14_0, g14_1, g14_2,
    g14_3, g14_4, g14_5, g14_6, g14_7, g14_6, g14_5, g14_4, g14_3, g14_2, g15_1, g16_1, g17_1, g18_1, g19_1, g20_1, g21_1,
    g22_1, g22_2, g22_3, g22_4, g22_5, g22_6, g21_7, g20_8, g20_7, g20_6, g20_5, g20_4, g21_3, g22_2, g22_1, g22_0]
  segments:
  - [0, 19]
  - [19, 39]
  - [39, 47]
  landmarks: [copier1, microwave1, door12]
- id: office-floor-s2-d21
  text: go through the door, turn right.
  start: {x: 1.0, y: 18.0, theta: 1.570796}
  path: [g-10_7, g-9_7, g-8_7, g-7_7, g-6_7, g-5_7, g-4_8, g-3_9, g-2_9, g-1_9, g-1_8, g-1_7, g-1_6, g-1_5]
  segments:
  - [0, 9]
  - [9, 13]
  landmarks: [door8, null]
- id: office-floor-s2-d22
  text: turn right, go to the tank, go towards the mailbox.
  start: {x: 15.0, y: 21.0, theta: -1.570796}
  path: [g4_10, g3_10, g2_10, g1_10, g1_9, g1_8, g1_7, g2_6, g3_5, g4_4, g4_3, g5_2, g5_1, g4_1, g3_1, g2_1, g3_1, g4_1, g5_1,
    g6_1, g7_1, g8_1, g9_1, g10_1, g11_1, g12_1, g13_1, g14_1, g15_1, g16_1, g17_1, g18_1, g19_1, g20_1, g21_1, g22_1, g23_1]
  segments:
  - [0, 3]
  - [3, 15]
  - [15, 36]
  landmarks: [null, tank1, mailbox1]
- id: office-floor-s2-d23
  text: go through the door, turn left, turn left to the desk, walk towards the tank.
  start: {x: 10.0, y: 9.0, theta: 0.0}
  path: [g-1_-2, g0_-2, g1_-1, g1_0, g1_1, g0_1, g-1_1, g-2_1, g-3_1, g-4_0, g-4_-1, g-5_-2, g-6_-3, g-5_-2, g-4_-1, g-4_0,
    g-3_0, g-2_0, g-1_1, g0_1, g1_1, g2_1]
  segments:
  - [0, 4]
  - [4, 8]
  - [8, 12]
  - [12, 21]
  landmarks: [door3, null, desk1, tank1]
- id: office-floor-s2-d24
  text: turn right.
  start: {x: 30.0, y: 8.0, theta: 0.0}
  path: [g19_-3, g19_-4, g19_-5, g19_-6]
  segments:
  - [0, 3]
  landmarks: [null]
