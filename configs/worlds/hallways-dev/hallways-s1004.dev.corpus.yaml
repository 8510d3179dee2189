# Development set on hallways-s1004 (`langmap worlds hallways --seed 1004`, a training seed): 24 directions
# written by hand from the world's map before the robot followed any of them. For finding what fails while
# tuning; not a held-out set.
world: hallways-s1004.yaml
directions:
- id: hallways-s1004-dev-d1
  text: Go straight to the intersection and turn right. Walk down the grass carpet to the end. Then turn right and go to the
    bench at the end of the hall.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1
  - p3_1n1
  - p3_1n2
  - p3_1n3
  - p3_2
  - p3_2e1
  - p3_2e2
  - p4_2
  goal:
    x: 20.0
    y: 12.0
- id: hallways-s1004-dev-d2
  text: Go past the mountain picture and keep going down the blue tile hallway. At the end, where the chair is, turn left.
    Follow the concrete floor until the hall turns, and stop at the corner.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1
  - p2_1e2
  - p2_1e1
  - p2_1
  - p2_0n3
  - p2_0n2
  - p2_0n1
  - p2_0
  goal:
    x: 10.0
    y: 0.0
- id: hallways-s1004-dev-d3
  text: Turn around. Walk down the yellow tile hallway past the chair, and keep going to the end of the hall. Turn left and
    go to the coat rack.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1e2
  - p4_1
  - p4_1e1
  - p4_1e2
  - p4_1e3
  - p4_1e4
  - p5_1
  - p5_1n1
  - p5_1n2
  - p5_1n3
  - p5_2
  goal:
    x: 28.0
    y: 12.0
- id: hallways-s1004-dev-d4
  text: Turn around and go to the first intersection. Turn right there and walk down the concrete hall until you reach the
    sofa. Face the sofa.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1e2
  - p4_1
  - p4_0n3
  - p4_0n2
  - p4_0n1
  - p4_0
  goal:
    x: 20.0
    y: 0.0
    heading: -1.570796
- id: hallways-s1004-dev-d5
  text: Go forward to the intersection with the mountain picture, and take a right onto the grass carpet. At the fish picture
    turn left. Go straight through the next intersection and follow the concrete floor to the corner.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1
  - p3_1n1
  - p3_1n2
  - p3_1n3
  - p3_2
  - p2_2e2
  - p2_2e1
  - p2_2
  - p1_2e2
  - p1_2e1
  - p1_2
  - p0_2e2
  - p0_2e1
  - p0_2
  goal:
    x: 0.0
    y: 12.0
- id: hallways-s1004-dev-d6
  text: Walk forward two intersections. Turn right at the chair and go up the brick floor hallway. Stop at the next intersection.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1
  - p2_1e2
  - p2_1e1
  - p2_1
  - p2_1n1
  - p2_1n2
  - p2_1n3
  - p2_2
  goal:
    x: 10.0
    y: 12.0
- id: hallways-s1004-dev-d7
  text: Take the first left and follow that hall around the corner. Keep going along the concrete floor all the way to the
    easel.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1
  - p2_1e2
  - p2_1e1
  - p2_1
  - p2_0n3
  - p2_0n2
  - p2_0n1
  - p2_0
  - p1_0e2
  - p1_0e1
  - p1_0
  - p0_0e2
  - p0_0e1
  - p0_0
  goal:
    x: 0.0
    y: 0.0
- id: hallways-s1004-dev-d8
  text: Walk up the concrete hall past the lighthouse picture to the intersection. Turn right and go down the yellow tile
    hallway to the end. Turn right again and walk to the end of the black stone floor.
  start:
    x: 20.0
    y: 0.0
    theta: 1.570796
  path:
  - p4_0
  - p4_0n1
  - p4_0n2
  - p4_0n3
  - p4_1
  - p4_1e1
  - p4_1e2
  - p4_1e3
  - p4_1e4
  - p5_1
  - p5_0n3
  - p5_0n2
  - p5_0n1
  - p5_0
  goal:
    x: 28.0
    y: 0.0
- id: hallways-s1004-dev-d9
  text: Go up to the chair at the intersection and turn left. Go past the mountain picture, and at the second intersection
    turn right. Walk up the brick hall and stop where it ends.
  start:
    x: 20.0
    y: 0.0
    theta: 1.570796
  path:
  - p4_0
  - p4_0n1
  - p4_0n2
  - p4_0n3
  - p4_1
  - p3_1e2
  - p3_1e1
  - p3_1
  - p2_1e2
  - p2_1e1
  - p2_1
  - p2_1n1
  - p2_1n2
  - p2_1n3
  - p2_2
  goal:
    x: 10.0
    y: 12.0
- id: hallways-s1004-dev-d10
  text: Head north to the intersection, then turn left. Turn right at the next intersection onto the grass carpet. At the
    end of it, turn right and go to the sailboat picture.
  start:
    x: 20.0
    y: 0.0
    theta: 1.570796
  path:
  - p4_0
  - p4_0n1
  - p4_0n2
  - p4_0n3
  - p4_1
  - p3_1e2
  - p3_1e1
  - p3_1
  - p3_1n1
  - p3_1n2
  - p3_1n3
  - p3_2
  - p3_2e1
  - p3_2e2
  - p4_2
  goal:
    x: 20.0
    y: 12.0
- id: hallways-s1004-dev-d11
  text: Walk down the blue tile hall to the intersection. Turn right and go along the yellow tile floor. Go past the chair
    and the mountain picture, and stop at the chair at the end of the blue tile hall.
  start:
    x: 28.0
    y: 12.0
    theta: -1.570796
  path:
  - p5_2
  - p5_1n3
  - p5_1n2
  - p5_1n1
  - p5_1
  - p4_1e4
  - p4_1e3
  - p4_1e2
  - p4_1e1
  - p4_1
  - p3_1e2
  - p3_1e1
  - p3_1
  - p2_1e2
  - p2_1e1
  - p2_1
  goal:
    x: 10.0
    y: 6.0
- id: hallways-s1004-dev-d12
  text: Go straight down the hallway and cross the intersection. Keep going on the black stone floor until it dead-ends.
  start:
    x: 28.0
    y: 12.0
    theta: -1.570796
  path:
  - p5_2
  - p5_1n3
  - p5_1n2
  - p5_1n1
  - p5_1
  - p5_0n3
  - p5_0n2
  - p5_0n1
  - p5_0
  goal:
    x: 28.0
    y: 0.0
- id: hallways-s1004-dev-d13
  text: Go to the intersection and make a right. Take your first left and follow the concrete floor down to the sofa.
  start:
    x: 28.0
    y: 12.0
    theta: -1.570796
  path:
  - p5_2
  - p5_1n3
  - p5_1n2
  - p5_1n1
  - p5_1
  - p4_1e4
  - p4_1e3
  - p4_1e2
  - p4_1e1
  - p4_1
  - p4_0n3
  - p4_0n2
  - p4_0n1
  - p4_0
  goal:
    x: 20.0
    y: 0.0
- id: hallways-s1004-dev-d14
  text: Walk along the concrete floor to the corner and turn left. Go straight through the intersection with the chair and
    continue up the brick hallway. At the top, turn right and go to the fish picture.
  start:
    x: 0.0
    y: 0.0
    theta: 0.0
  path:
  - p0_0
  - p0_0e1
  - p0_0e2
  - p1_0
  - p1_0e1
  - p1_0e2
  - p2_0
  - p2_0n1
  - p2_0n2
  - p2_0n3
  - p2_1
  - p2_1n1
  - p2_1n2
  - p2_1n3
  - p2_2
  - p2_2e1
  - p2_2e2
  - p3_2
  goal:
    x: 15.0
    y: 12.0
- id: hallways-s1004-dev-d15
  text: Go down the hall to the corner and turn left. At the chair, turn right onto the blue tiles. Go past the mountain picture,
    then past a second chair, and keep going to the end of the yellow tile hall. Turn left there and stop at the end.
  start:
    x: 0.0
    y: 0.0
    theta: 0.0
  path:
  - p0_0
  - p0_0e1
  - p0_0e2
  - p1_0
  - p1_0e1
  - p1_0e2
  - p2_0
  - p2_0n1
  - p2_0n2
  - p2_0n3
  - p2_1
  - p2_1e1
  - p2_1e2
  - p3_1
  - p3_1e1
  - p3_1e2
  - p4_1
  - p4_1e1
  - p4_1e2
  - p4_1e3
  - p4_1e4
  - p5_1
  - p5_1n1
  - p5_1n2
  - p5_1n3
  - p5_2
  goal:
    x: 28.0
    y: 12.0
- id: hallways-s1004-dev-d16
  text: Turn left and walk up the concrete hall. You'll pass two doors on your left. At the corner turn right, go straight
    through the intersection, and follow the blue tile floor to the next intersection. Face the fish picture.
  start:
    x: 0.0
    y: 0.0
    theta: 0.0
  path:
  - p0_0
  - p0_0n1
  - p0_0n2
  - p0_0n3
  - p0_1
  - p0_1n1
  - p0_1n2
  - p0_1n3
  - p0_2
  - p0_2e1
  - p0_2e2
  - p1_2
  - p1_2e1
  - p1_2e2
  - p2_2
  - p2_2e1
  - p2_2e2
  - p3_2
  goal:
    x: 15.0
    y: 12.0
    heading: 1.570796
- id: hallways-s1004-dev-d17
  text: Walk down the blue tile hall to the fish picture and turn left. Go down the grass carpet, and at the intersection
    turn left again. Go past the chair and turn right at the next intersection. Stop at the sofa.
  start:
    x: 20.0
    y: 12.0
    theta: 3.141593
  path:
  - p4_2
  - p3_2e2
  - p3_2e1
  - p3_2
  - p3_1n3
  - p3_1n2
  - p3_1n1
  - p3_1
  - p3_1e1
  - p3_1e2
  - p4_1
  - p4_0n3
  - p4_0n2
  - p4_0n1
  - p4_0
  goal:
    x: 20.0
    y: 0.0
- id: hallways-s1004-dev-d18
  text: Go straight for about 5 meters, then keep going through the intersection and along the blue tile floor to the next
    one. Turn left and walk down the brick floor past the chair. Follow the concrete hall to the corner.
  start:
    x: 20.0
    y: 12.0
    theta: 3.141593
  path:
  - p4_2
  - p3_2e2
  - p3_2e1
  - p3_2
  - p2_2e2
  - p2_2e1
  - p2_2
  - p2_1n3
  - p2_1n2
  - p2_1n1
  - p2_1
  - p2_0n3
  - p2_0n2
  - p2_0n1
  - p2_0
  goal:
    x: 10.0
    y: 0.0
- id: hallways-s1004-dev-d19
  text: Go west through two intersections and continue on the concrete floor to the corner. Turn left and walk down the long
    hall past the doors to the easel.
  start:
    x: 20.0
    y: 12.0
    theta: 3.141593
  path:
  - p4_2
  - p3_2e2
  - p3_2e1
  - p3_2
  - p2_2e2
  - p2_2e1
  - p2_2
  - p1_2e2
  - p1_2e1
  - p1_2
  - p0_2e2
  - p0_2e1
  - p0_2
  - p0_1n3
  - p0_1n2
  - p0_1n1
  - p0_1
  - p0_0n3
  - p0_0n2
  - p0_0n1
  - p0_0
  goal:
    x: 0.0
    y: 0.0
- id: hallways-s1004-dev-d20
  text: Go past the mountain picture to the chair at the next intersection. Turn left and walk to the corner. Turn right and
    go to the end of the concrete floor where the easel is.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1
  - p2_1e2
  - p2_1e1
  - p2_1
  - p2_0n3
  - p2_0n2
  - p2_0n1
  - p2_0
  - p1_0e2
  - p1_0e1
  - p1_0
  - p0_0e2
  - p0_0e1
  - p0_0
  goal:
    x: 0.0
    y: 0.0
- id: hallways-s1004-dev-d21
  text: Turn right onto the grass carpet at the intersection in front of you. Walk down it to the end, then take a left. Go
    straight through the next intersection, and stop halfway down the concrete hall.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1
  - p3_1n1
  - p3_1n2
  - p3_1n3
  - p3_2
  - p2_2e2
  - p2_2e1
  - p2_2
  - p1_2e2
  - p1_2e1
  - p1_2
  goal:
    x: 5.0
    y: 12.0
- id: hallways-s1004-dev-d22
  text: Turn around and go down the yellow tile hallway past the first intersection. At the end turn right and go to the end
    of the black stone floor.
  start:
    x: 16.667
    y: 6.0
    theta: 3.141593
  path:
  - p3_1e1
  - p3_1e2
  - p4_1
  - p4_1e1
  - p4_1e2
  - p4_1e3
  - p4_1e4
  - p5_1
  - p5_0n3
  - p5_0n2
  - p5_0n1
  - p5_0
  goal:
    x: 28.0
    y: 0.0
- id: hallways-s1004-dev-d23
  text: Go up the concrete hall to the chair. Turn right and follow the blue tile floor to the next intersection. Turn left
    and go down the grass carpet. At the end, turn right and stop at the bench.
  start:
    x: 10.0
    y: 0.0
    theta: 1.570796
  path:
  - p2_0
  - p2_0n1
  - p2_0n2
  - p2_0n3
  - p2_1
  - p2_1e1
  - p2_1e2
  - p3_1
  - p3_1n1
  - p3_1n2
  - p3_1n3
  - p3_2
  - p3_2e1
  - p3_2e2
  - p4_2
  goal:
    x: 20.0
    y: 12.0
- id: hallways-s1004-dev-d24
  text: Walk straight up two intersections, on concrete and then on brick. Turn left and go to the end of the hall. Turn left
    again and follow it to the easel.
  start:
    x: 10.0
    y: 0.0
    theta: 1.570796
  path:
  - p2_0
  - p2_0n1
  - p2_0n2
  - p2_0n3
  - p2_1
  - p2_1n1
  - p2_1n2
  - p2_1n3
  - p2_2
  - p1_2e2
  - p1_2e1
  - p1_2
  - p0_2e2
  - p0_2e1
  - p0_2
  - p0_1n3
  - p0_1n2
  - p0_1n1
  - p0_1
  - p0_0n3
  - p0_0n2
  - p0_0n1
  - p0_0
  goal:
    x: 0.0
    y: 0.0
