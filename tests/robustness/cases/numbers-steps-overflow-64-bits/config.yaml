include: base.yaml
run: {steps: 99999999999999999999}
