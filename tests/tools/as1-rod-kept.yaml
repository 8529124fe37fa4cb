# as1 with its rod subassembly (the rod and the two nuts screwed on its ends) kept as one part:
# the nuts stand outside both L-brackets, so the rod can never leave (cli.plan.keep_together).
step: ../../datasets/realcad/as1-oc-214.stp
keep_together: [rod-assembly]
clearance: 0.05
repair: [all]
parts:
  plate-1: {fixed: true}
