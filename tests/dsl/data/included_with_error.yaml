include: bad_base.yaml
