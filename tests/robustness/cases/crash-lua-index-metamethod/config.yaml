include: base.yaml
demons:
  - name: v
    question: {r: {file: meta_index.lua, function: progress}}
