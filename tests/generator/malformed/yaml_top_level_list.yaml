# expect: 3:1: expected the description to be a mapping of keys, got a list
# defect: the document is a list, not a mapping
- name: malformed_case
- horizon: 10
