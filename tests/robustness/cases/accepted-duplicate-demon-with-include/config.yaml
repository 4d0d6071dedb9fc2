include: base.yaml
demons:
  - name: v
    answer: {lambda: 0.1}
  - name: w
  - name: v
    answer: {lambda: 0.9}
