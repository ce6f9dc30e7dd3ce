start: [0, 0
risks: []
