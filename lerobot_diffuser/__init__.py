"""lerobot-diffuser: Diffuser and Decision Diffuser planners for LeRobot.

Importing this package registers, into LeRobot's factories, the policy configs `diffuser` and
`decision_diffuser` and the env config `robosuite`, and installs the command-line behaviour of
`lerobot_diffuser.cli` (one-line errors with exit status 2, quiet start-up logs) and the
per-feature training windows of `lerobot_diffuser.policies.common.delta_timestamps` and the
one-column dataset queries of `lerobot_diffuser.data.column_views`. LeRobot imports
it through the discovery module `lerobot_policy_diffuser`.
"""

from lerobot_diffuser import cli

cli.install()

from lerobot_diffuser.data import column_views  # noqa: E402
from lerobot_diffuser.policies.common import delta_timestamps  # noqa: E402

delta_timestamps.install()  # per-feature training windows in lerobot-train (LeRobot issue 2794)
column_views.install()  # windowed dataset queries one column at a time (same values, faster)

from lerobot_diffuser import envs  # noqa: E402, F401  (registers --env.type=robosuite)
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (  # noqa: E402, F401
    DecisionDiffuserConfig,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig  # noqa: E402, F401
