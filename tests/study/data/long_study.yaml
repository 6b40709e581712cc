# 2 cells x 30 runs of the small scenario: long enough (with --jobs 1) to be killed mid-way.
name: long
runs: 30
scenario: small.yaml
axes:
  variant:
    nearest: {set: [auction.method=nearest]}
    d3: {set: [auction.depth=3]}
