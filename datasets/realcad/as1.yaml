# The CAx-IF as1 assembly (as1-oc-214.stp beside this file) with what its geometry cannot say:
# which nut is screwed on which bolt and on the rod, and that the base plate stays. Written from
# the model (apart inspect as1-oc-214.stp lists each bolt overlapping its nut, and the rod its two
# nuts, where the tessellated threads meet). A nut threaded on a bolt blocks the bolt in every
# direction while it is on (the nut must come off first). Bolts sit in their holes with the
# nominal diameter, and tessellated cylinders of equal radius interfere: a clearance of 0.05 mm
# separates them (apart refuses overlaps rather than guess). Tessellated threads and fillets have
# slivers: repair all.
step: as1-oc-214.stp
clearance: 0.05
repair: [all]
parts:
  plate-1: {fixed: true}
annotations:
  - threaded: [nut-3, bolt-1]
  - threaded: [nut-4, bolt-2]
  - threaded: [nut-5, bolt-3]
  - threaded: [nut-6, bolt-4]
  - threaded: [nut-7, bolt-5]
  - threaded: [nut-8, bolt-6]
  - threaded: [nut-1, rod-1]
  - threaded: [nut-2, rod-1]
