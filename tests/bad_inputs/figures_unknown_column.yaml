figures:
  - file: balance.png
    heading: Balancing
    panels:
      - ylabel: tilt (rad)
        curves:
          - {scenario: balance, y: tilt, title: alpha}
