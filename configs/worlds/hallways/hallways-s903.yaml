name: hallways-s903
robot: {x: 37.0, y: 0.0, theta: 3.141593}
sensor: {range: 5.0, fov_deg: 120.0}
walls:
- - [-1.0, -1.0]
  - [38.0, -1.0]
- - [-1.0, 1.0]
  - [8.0, 1.0]
- - [10.0, 1.0]
  - [16.0, 1.0]
- - [18.0, 1.0]
  - [23.0, 1.0]
- - [25.0, 1.0]
  - [36.0, 1.0]
- - [10.0, 8.0]
  - [16.0, 8.0]
- - [30.0, 8.0]
  - [36.0, 8.0]
- - [10.0, 10.0]
  - [16.0, 10.0]
- - [32.0, 10.0]
  - [36.0, 10.0]
- - [-1.0, 16.0]
  - [8.0, 16.0]
- - [10.0, 16.0]
  - [16.0, 16.0]
- - [25.0, 16.0]
  - [30.0, 16.0]
- - [32.0, 16.0]
  - [36.0, 16.0]
- - [-1.0, 18.0]
  - [18.0, 18.0]
- - [23.0, 18.0]
  - [38.0, 18.0]
- - [-1.0, -1.0]
  - [-1.0, 1.0]
- - [-1.0, 16.0]
  - [-1.0, 18.0]
- - [8.0, 1.0]
  - [8.0, 16.0]
- - [10.0, 1.0]
  - [10.0, 8.0]
- - [10.0, 10.0]
  - [10.0, 16.0]
- - [16.0, 1.0]
  - [16.0, 8.0]
- - [16.0, 10.0]
  - [16.0, 16.0]
- - [18.0, 1.0]
  - [18.0, 18.0]
- - [23.0, 1.0]
  - [23.0, 18.0]
- - [25.0, 1.0]
  - [25.0, 16.0]
- - [30.0, 8.0]
  - [30.0, 16.0]
- - [32.0, 10.0]
  - [32.0, 16.0]
- - [36.0, 1.0]
  - [36.0, 8.0]
- - [36.0, 10.0]
  - [36.0, 16.0]
- - [38.0, -1.0]
  - [38.0, 18.0]
objects:
- {id: lamp1, label: lamp, x: -0.55, y: 0.0}
- {id: easel1, label: easel, x: -0.55, y: 17.0}
- {id: plant1, label: plant, x: 9.55, y: -0.55}
- {id: stool1, label: stool, x: 17.55, y: -0.55}
- {id: chair1, label: chair, x: 16.45, y: 8.45}
- {id: mountain_picture1, label: mountain picture, x: 24.0, y: -0.85}
- {id: stool2, label: stool, x: 24.55, y: 16.45}
- {id: chair2, label: chair, x: 30.45, y: 8.45}
- {id: bench1, label: bench, x: 37.55, y: 8.45}
- {id: horse_picture1, label: horse picture, x: 37.85, y: 9.0}
- {id: bench2, label: bench, x: 36.45, y: 17.55}
- {id: door1, label: door, x: 3.563, y: 0.85}
- {id: door2, label: door, x: 2.226, y: -0.85}
- {id: mountain_picture2, label: mountain picture, x: 7.403, y: -0.85}
- {id: door3, label: door, x: 5.219, y: 16.15}
- {id: door4, label: door, x: 13.849, y: -0.85}
- {id: door5, label: door, x: 10.82, y: -0.85}
- {id: fish_picture1, label: fish picture, x: 11.331, y: 9.85}
- {id: door6, label: door, x: 13.817, y: 16.15}
- {id: door7, label: door, x: 17.85, y: 1.513}
- {id: sailboat_picture1, label: sailboat picture, x: 16.15, y: 6.369}
- {id: door8, label: door, x: 18.557, y: 0.85}
- {id: door9, label: door, x: 16.15, y: 14.991}
- {id: door10, label: door, x: 16.15, y: 13.314}
- {id: sailboat_picture2, label: sailboat picture, x: 17.85, y: 11.301}
- {id: door11, label: door, x: 24.85, y: 3.896}
- {id: door12, label: door, x: 24.85, y: 5.925}
- {id: eiffel_tower_picture1, label: eiffel tower picture, x: 23.15, y: 1.861}
- {id: door13, label: door, x: 26.873, y: -0.85}
- {id: sailboat_picture3, label: sailboat picture, x: 23.15, y: 14.565}
- {id: door14, label: door, x: 27.354, y: 16.15}
- {id: door15, label: door, x: 30.15, y: 13.922}
- {id: door16, label: door, x: 31.85, y: 11.29}
- {id: sailboat_picture4, label: sailboat picture, x: 31.85, y: 12.551}
- {id: eiffel_tower_picture2, label: eiffel tower picture, x: 32.826, y: 9.85}
- {id: mountain_picture3, label: mountain picture, x: 32.555, y: 17.85}
- {id: door17, label: door, x: 37.85, y: 4.712}
- {id: fish_picture2, label: fish picture, x: 36.15, y: 1.888}
- {id: door18, label: door, x: 37.85, y: 13.238}
- {id: sailboat_picture5, label: sailboat picture, x: 36.15, y: 11.475}
regions:
- id: hall1
  label: concrete floor
  polygon:
  - [-1.0, -1.0]
  - [8.0, -1.0]
  - [8.0, 1.0]
  - [-1.0, 1.0]
- id: hall2
  label: grass carpet
  polygon:
  - [-1.0, 16.0]
  - [8.0, 16.0]
  - [8.0, 18.0]
  - [-1.0, 18.0]
- id: hall3
  label: concrete floor
  polygon:
  - [10.0, -1.0]
  - [16.0, -1.0]
  - [16.0, 1.0]
  - [10.0, 1.0]
- id: hall4
  label: yellow tile floor
  polygon:
  - [8.0, 1.0]
  - [10.0, 1.0]
  - [10.0, 8.0]
  - [8.0, 8.0]
- id: hall5
  label: flower carpet
  polygon:
  - [10.0, 8.0]
  - [16.0, 8.0]
  - [16.0, 10.0]
  - [10.0, 10.0]
- id: hall6
  label: yellow tile floor
  polygon:
  - [8.0, 10.0]
  - [10.0, 10.0]
  - [10.0, 16.0]
  - [8.0, 16.0]
- id: hall7
  label: grass carpet
  polygon:
  - [10.0, 16.0]
  - [16.0, 16.0]
  - [16.0, 18.0]
  - [10.0, 18.0]
- id: hall8
  label: concrete floor
  polygon:
  - [18.0, -1.0]
  - [23.0, -1.0]
  - [23.0, 1.0]
  - [18.0, 1.0]
- id: hall9
  label: concrete floor
  polygon:
  - [16.0, 1.0]
  - [18.0, 1.0]
  - [18.0, 8.0]
  - [16.0, 8.0]
- id: hall10
  label: concrete floor
  polygon:
  - [16.0, 10.0]
  - [18.0, 10.0]
  - [18.0, 16.0]
  - [16.0, 16.0]
- id: hall11
  label: concrete floor
  polygon:
  - [25.0, -1.0]
  - [36.0, -1.0]
  - [36.0, 1.0]
  - [25.0, 1.0]
- id: hall12
  label: flower carpet
  polygon:
  - [23.0, 1.0]
  - [25.0, 1.0]
  - [25.0, 16.0]
  - [23.0, 16.0]
- id: hall13
  label: flower carpet
  polygon:
  - [25.0, 16.0]
  - [30.0, 16.0]
  - [30.0, 18.0]
  - [25.0, 18.0]
- id: hall14
  label: wood floor
  polygon:
  - [32.0, 8.0]
  - [36.0, 8.0]
  - [36.0, 10.0]
  - [32.0, 10.0]
- id: hall15
  label: brick floor
  polygon:
  - [30.0, 10.0]
  - [32.0, 10.0]
  - [32.0, 16.0]
  - [30.0, 16.0]
- id: hall16
  label: concrete floor
  polygon:
  - [32.0, 16.0]
  - [36.0, 16.0]
  - [36.0, 18.0]
  - [32.0, 18.0]
- id: hall17
  label: concrete floor
  polygon:
  - [36.0, 1.0]
  - [38.0, 1.0]
  - [38.0, 8.0]
  - [36.0, 8.0]
- id: hall18
  label: concrete floor
  polygon:
  - [36.0, 10.0]
  - [38.0, 10.0]
  - [38.0, 16.0]
  - [36.0, 16.0]
- id: intersection1
  label: intersection
  polygon:
  - [8.0, -1.0]
  - [10.0, -1.0]
  - [10.0, 1.0]
  - [8.0, 1.0]
- id: intersection2
  label: intersection
  polygon:
  - [8.0, 8.0]
  - [10.0, 8.0]
  - [10.0, 10.0]
  - [8.0, 10.0]
- id: intersection3
  label: intersection
  polygon:
  - [8.0, 16.0]
  - [10.0, 16.0]
  - [10.0, 18.0]
  - [8.0, 18.0]
- id: intersection4
  label: intersection
  polygon:
  - [16.0, -1.0]
  - [18.0, -1.0]
  - [18.0, 1.0]
  - [16.0, 1.0]
- id: intersection5
  label: intersection
  polygon:
  - [16.0, 8.0]
  - [18.0, 8.0]
  - [18.0, 10.0]
  - [16.0, 10.0]
- id: corner6
  label: corner
  polygon:
  - [16.0, 16.0]
  - [18.0, 16.0]
  - [18.0, 18.0]
  - [16.0, 18.0]
- id: intersection7
  label: intersection
  polygon:
  - [23.0, -1.0]
  - [25.0, -1.0]
  - [25.0, 1.0]
  - [23.0, 1.0]
- id: corner8
  label: corner
  polygon:
  - [23.0, 16.0]
  - [25.0, 16.0]
  - [25.0, 18.0]
  - [23.0, 18.0]
- id: corner9
  label: corner
  polygon:
  - [30.0, 8.0]
  - [32.0, 8.0]
  - [32.0, 10.0]
  - [30.0, 10.0]
- id: intersection10
  label: intersection
  polygon:
  - [30.0, 16.0]
  - [32.0, 16.0]
  - [32.0, 18.0]
  - [30.0, 18.0]
- id: corner11
  label: corner
  polygon:
  - [36.0, -1.0]
  - [38.0, -1.0]
  - [38.0, 1.0]
  - [36.0, 1.0]
- id: intersection12
  label: intersection
  polygon:
  - [36.0, 8.0]
  - [38.0, 8.0]
  - [38.0, 10.0]
  - [36.0, 10.0]
- id: corner13
  label: corner
  polygon:
  - [36.0, 16.0]
  - [38.0, 16.0]
  - [38.0, 18.0]
  - [36.0, 18.0]
places:
  nodes:
    p0_0: [0.0, 0.0]
    p0_2: [0.0, 17.0]
    p1_0: [9.0, 0.0]
    p1_1: [9.0, 9.0]
    p1_2: [9.0, 17.0]
    p2_0: [17.0, 0.0]
    p2_1: [17.0, 9.0]
    p2_2: [17.0, 17.0]
    p3_0: [24.0, 0.0]
    p3_1: [24.0, 9.0]
    p3_2: [24.0, 17.0]
    p4_0: [31.0, 0.0]
    p4_1: [31.0, 9.0]
    p4_2: [31.0, 17.0]
    p5_0: [37.0, 0.0]
    p5_1: [37.0, 9.0]
    p5_2: [37.0, 17.0]
    p0_0e1: [1.5, 0.0]
    p0_0e2: [3.0, 0.0]
    p0_0e3: [4.5, 0.0]
    p0_0e4: [6.0, 0.0]
    p0_0e5: [7.5, 0.0]
    p0_2e1: [1.5, 17.0]
    p0_2e2: [3.0, 17.0]
    p0_2e3: [4.5, 17.0]
    p0_2e4: [6.0, 17.0]
    p0_2e5: [7.5, 17.0]
    p1_0n1: [9.0, 1.5]
    p1_0n2: [9.0, 3.0]
    p1_0n3: [9.0, 4.5]
    p1_0n4: [9.0, 6.0]
    p1_0n5: [9.0, 7.5]
    p1_0e1: [10.6, 0.0]
    p1_0e2: [12.2, 0.0]
    p1_0e3: [13.8, 0.0]
    p1_0e4: [15.4, 0.0]
    p1_1n1: [9.0, 10.6]
    p1_1n2: [9.0, 12.2]
    p1_1n3: [9.0, 13.8]
    p1_1n4: [9.0, 15.4]
    p1_1e1: [10.6, 9.0]
    p1_1e2: [12.2, 9.0]
    p1_1e3: [13.8, 9.0]
    p1_1e4: [15.4, 9.0]
    p1_2e1: [10.6, 17.0]
    p1_2e2: [12.2, 17.0]
    p1_2e3: [13.8, 17.0]
    p1_2e4: [15.4, 17.0]
    p2_0n1: [17.0, 1.5]
    p2_0n2: [17.0, 3.0]
    p2_0n3: [17.0, 4.5]
    p2_0n4: [17.0, 6.0]
    p2_0n5: [17.0, 7.5]
    p2_0e1: [18.4, 0.0]
    p2_0e2: [19.8, 0.0]
    p2_0e3: [21.2, 0.0]
    p2_0e4: [22.6, 0.0]
    p2_1n1: [17.0, 10.6]
    p2_1n2: [17.0, 12.2]
    p2_1n3: [17.0, 13.8]
    p2_1n4: [17.0, 15.4]
    p3_0n1: [24.0, 1.5]
    p3_0n2: [24.0, 3.0]
    p3_0n3: [24.0, 4.5]
    p3_0n4: [24.0, 6.0]
    p3_0n5: [24.0, 7.5]
    p3_0e1: [25.4, 0.0]
    p3_0e2: [26.8, 0.0]
    p3_0e3: [28.2, 0.0]
    p3_0e4: [29.6, 0.0]
    p3_1n1: [24.0, 10.6]
    p3_1n2: [24.0, 12.2]
    p3_1n3: [24.0, 13.8]
    p3_1n4: [24.0, 15.4]
    p3_2e1: [25.4, 17.0]
    p3_2e2: [26.8, 17.0]
    p3_2e3: [28.2, 17.0]
    p3_2e4: [29.6, 17.0]
    p4_0e1: [32.5, 0.0]
    p4_0e2: [34.0, 0.0]
    p4_0e3: [35.5, 0.0]
    p4_1n1: [31.0, 10.6]
    p4_1n2: [31.0, 12.2]
    p4_1n3: [31.0, 13.8]
    p4_1n4: [31.0, 15.4]
    p4_1e1: [32.5, 9.0]
    p4_1e2: [34.0, 9.0]
    p4_1e3: [35.5, 9.0]
    p4_2e1: [32.5, 17.0]
    p4_2e2: [34.0, 17.0]
    p4_2e3: [35.5, 17.0]
    p5_0n1: [37.0, 1.5]
    p5_0n2: [37.0, 3.0]
    p5_0n3: [37.0, 4.5]
    p5_0n4: [37.0, 6.0]
    p5_0n5: [37.0, 7.5]
    p5_1n1: [37.0, 10.6]
    p5_1n2: [37.0, 12.2]
    p5_1n3: [37.0, 13.8]
    p5_1n4: [37.0, 15.4]
  edges:
  - [p0_0, p0_0e1]
  - [p0_0e1, p0_0e2]
  - [p0_0e2, p0_0e3]
  - [p0_0e3, p0_0e4]
  - [p0_0e4, p0_0e5]
  - [p0_0e5, p1_0]
  - [p0_2, p0_2e1]
  - [p0_2e1, p0_2e2]
  - [p0_2e2, p0_2e3]
  - [p0_2e3, p0_2e4]
  - [p0_2e4, p0_2e5]
  - [p0_2e5, p1_2]
  - [p1_0, p1_0n1]
  - [p1_0n1, p1_0n2]
  - [p1_0n2, p1_0n3]
  - [p1_0n3, p1_0n4]
  - [p1_0n4, p1_0n5]
  - [p1_0n5, p1_1]
  - [p1_0, p1_0e1]
  - [p1_0e1, p1_0e2]
  - [p1_0e2, p1_0e3]
  - [p1_0e3, p1_0e4]
  - [p1_0e4, p2_0]
  - [p1_1, p1_1n1]
  - [p1_1n1, p1_1n2]
  - [p1_1n2, p1_1n3]
  - [p1_1n3, p1_1n4]
  - [p1_1n4, p1_2]
  - [p1_1, p1_1e1]
  - [p1_1e1, p1_1e2]
  - [p1_1e2, p1_1e3]
  - [p1_1e3, p1_1e4]
  - [p1_1e4, p2_1]
  - [p1_2, p1_2e1]
  - [p1_2e1, p1_2e2]
  - [p1_2e2, p1_2e3]
  - [p1_2e3, p1_2e4]
  - [p1_2e4, p2_2]
  - [p2_0, p2_0n1]
  - [p2_0n1, p2_0n2]
  - [p2_0n2, p2_0n3]
  - [p2_0n3, p2_0n4]
  - [p2_0n4, p2_0n5]
  - [p2_0n5, p2_1]
  - [p2_0, p2_0e1]
  - [p2_0e1, p2_0e2]
  - [p2_0e2, p2_0e3]
  - [p2_0e3, p2_0e4]
  - [p2_0e4, p3_0]
  - [p2_1, p2_1n1]
  - [p2_1n1, p2_1n2]
  - [p2_1n2, p2_1n3]
  - [p2_1n3, p2_1n4]
  - [p2_1n4, p2_2]
  - [p3_0, p3_0n1]
  - [p3_0n1, p3_0n2]
  - [p3_0n2, p3_0n3]
  - [p3_0n3, p3_0n4]
  - [p3_0n4, p3_0n5]
  - [p3_0n5, p3_1]
  - [p3_0, p3_0e1]
  - [p3_0e1, p3_0e2]
  - [p3_0e2, p3_0e3]
  - [p3_0e3, p3_0e4]
  - [p3_0e4, p4_0]
  - [p3_1, p3_1n1]
  - [p3_1n1, p3_1n2]
  - [p3_1n2, p3_1n3]
  - [p3_1n3, p3_1n4]
  - [p3_1n4, p3_2]
  - [p3_2, p3_2e1]
  - [p3_2e1, p3_2e2]
  - [p3_2e2, p3_2e3]
  - [p3_2e3, p3_2e4]
  - [p3_2e4, p4_2]
  - [p4_0, p4_0e1]
  - [p4_0e1, p4_0e2]
  - [p4_0e2, p4_0e3]
  - [p4_0e3, p5_0]
  - [p4_1, p4_1n1]
  - [p4_1n1, p4_1n2]
  - [p4_1n2, p4_1n3]
  - [p4_1n3, p4_1n4]
  - [p4_1n4, p4_2]
  - [p4_1, p4_1e1]
  - [p4_1e1, p4_1e2]
  - [p4_1e2, p4_1e3]
  - [p4_1e3, p5_1]
  - [p4_2, p4_2e1]
  - [p4_2e1, p4_2e2]
  - [p4_2e2, p4_2e3]
  - [p4_2e3, p5_2]
  - [p5_0, p5_0n1]
  - [p5_0n1, p5_0n2]
  - [p5_0n2, p5_0n3]
  - [p5_0n3, p5_0n4]
  - [p5_0n4, p5_0n5]
  - [p5_0n5, p5_1]
  - [p5_1, p5_1n1]
  - [p5_1n1, p5_1n2]
  - [p5_1n2, p5_1n3]
  - [p5_1n3, p5_1n4]
  - [p5_1n4, p5_2]
