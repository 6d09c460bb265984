# No `name:` key: mpcgen-solver-name must fail with file:line:column.
model:
  states: [x]
