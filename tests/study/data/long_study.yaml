# 2 cells x 30 runs of the small scenario: long enough (with --jobs 1) to be killed mid-way.
name: long
runs: 30
scenario: small.yaml
set: [tasks.initial=30]   # slower runs: a wider window to kill the study in
axes:
  variant:
    nearest: {set: [auction.method=nearest]}
    d3: {set: [auction.depth=3]}
