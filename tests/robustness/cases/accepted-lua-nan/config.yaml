include: base.yaml
demons:
  - name: v
    question: {r: {file: nan.lua, function: r}}
