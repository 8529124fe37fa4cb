# No generator family is called sphere_pack.
name: bad
datasets:
  - {name: spheres, generate: {family: sphere_pack, n: 3}}
solvers:
  - {solver: exact}
