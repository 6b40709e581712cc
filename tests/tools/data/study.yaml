# A study (docs/studies.md) of the same tiny scenarios: tools/figures must read its layout
# (a leading `cell` column; snapshots under cells/<cell>/) as it reads plain run folders.
name: figures-test
parts:
  - name: s3
    scenario: s3.yaml
    runs: 1
  - name: s1
    scenario: s1.yaml
    runs: 2
    axes:
      map:
        a: {set: [map.image=map_a.png, name=s1-map-a]}
        b: {set: [map.image=map_b.png, name=s1-map-b]}
      variant:
        nearest: {set: [auction.method=nearest]}
        d2: {set: [auction.depth=2]}
        d3: {set: [auction.depth=3]}
  - name: s2
    scenario: s2.yaml
    runs: 2
    axes:
      variant:
        nearest: {set: [auction.method=nearest]}
        d3: {set: [auction.depth=3]}
