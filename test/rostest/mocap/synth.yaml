bodies:
  - name: robot1
    robot: robot1
  - id: 2
    robot: robot2
