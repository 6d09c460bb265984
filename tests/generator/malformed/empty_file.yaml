# expect: 1:1: the description is empty; expected a mapping with 'name', 'model', 'horizon', 'cost'
# defect: nothing but this comment
