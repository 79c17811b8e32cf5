bodies:
  - name: RaceQuad
    robot: racequad
