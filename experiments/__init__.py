"""The paper's tables on this benchmark (issue 23): a plan of every run, executed stage by stage.

``python -m experiments.run --scale {small,alfred} --stage {data,train,ppo,evaluate,analyze,all}``
runs what is missing of a stage (skipping runs whose result file exists, resuming runs whose
checkpoint or partial output exists) within ``--budget-minutes``; ``python -m
experiments.report --scale S`` writes its section of ``docs/RESULTS.md`` from the small result
files under ``experiments/results/<scale>/``. Run directories (checkpoints, exported models,
per-episode records) live under ``runs/experiments/<scale>/`` and are never committed.
"""
