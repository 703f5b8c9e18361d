"""rrl_analysis: the reproduction's Python side (see analysis/README.md).

files      the one atomic write (text, bytes, JSON, matplotlib figures) and the readers
runner     running commands: logs, progress lines, parallel batches, time estimates
registry   Context, Step and Experiment: what an experiment runs
report     markdown helpers and the settings table (paper vs ours) of the report
paper      the numbers the paper prints; tasks: the task constants the outputs do not carry
swingup    readers and statistics of pendulum_swingup / cartpole_swingup folders
fig3, pendulum, table1, gamma_search, cartpole, maps, zoo (opt-in)
           one module per experiment: its registry entry (steps) and its report section
"""

import os

# The repository that holds this package, and its analysis/ folder.
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ANALYSIS = os.path.join(REPO, "analysis")
