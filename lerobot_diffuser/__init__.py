"""lerobot-diffuser: Diffuser and Decision Diffuser planners for LeRobot.

Importing this package registers, into LeRobot's factories, the policy configs `diffuser` and
`decision_diffuser` and the env config `robosuite`. LeRobot imports it through the discovery
module `lerobot_policy_diffuser`.
"""

from lerobot_diffuser import envs  # noqa: F401  (registers --env.type=robosuite)
from lerobot_diffuser.policies.decision_diffuser.configuration_decision_diffuser import (  # noqa: F401
    DecisionDiffuserConfig,
)
from lerobot_diffuser.policies.diffuser.configuration_diffuser import DiffuserConfig  # noqa: F401
