%YAML 1.2
---
start: !!str [0, 0]
...
--- second document
