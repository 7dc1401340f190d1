stages:
  collect:
    matrix:
      suite: ${suites}
    cmd: python stages/collect.py ${item.suite}
    deps:
      - stages/collect.py
      - stages/_common.py
      - edpa/envs
      - edpa/experts
      - edpa/data
      - edpa/executors.py
    params:
      - tasks
      - env
      - collect
    outs:
      - data/demos/${item.suite}
    metrics:
      - reports/metrics/collect_${item.suite}.json:
          cache: false
