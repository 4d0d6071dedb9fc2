include: base.yaml
demons:
  - name: v
    question: {r: {file: cumulant.lua, function: r}}
