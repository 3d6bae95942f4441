# expect: malformed_yaml.yaml
case:
  name: [unclosed
