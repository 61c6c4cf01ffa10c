"""lerobot-diffuser: Diffuser and Decision Diffuser planners for LeRobot.

Importing this package registers, into LeRobot's factories, the policy configs `diffuser` and
`decision_diffuser`, the env config `robosuite`, the robot `robosuite_panda` and the teleoperator
`robosuite_expert`, and installs what `lerobot_diffuser.compat`
holds, each scoped to our own policies, configs and commands: one-line errors for our configs,
per-feature training windows and one-column dataset queries for our planners. Every other policy
and command of LeRobot behaves as without this package. LeRobot imports it through the discovery
module `lerobot_policy_diffuser`.
"""

from lerobot_diffuser import compat

compat.install()

from lerobot_diffuser import envs  # noqa: E402, F401  (registers --env.type=robosuite)
from lerobot_diffuser import robots  # noqa: E402, F401  (--robot.type=robosuite_panda, --teleop.type=robosuite_expert)
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (  # noqa: E402, F401
    DecisionDiffuserConfig,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig  # noqa: E402, F401
