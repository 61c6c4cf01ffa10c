"""Small MuJoCo model queries shared by the envs and the collision filter (MuJoCo only, no robosuite)."""

import numpy as np


def body_subtree_geoms(model, root_body_id: int) -> np.ndarray:
    """Boolean mask over geoms: True for every geom attached to `root_body_id` or a descendant."""
    in_subtree = np.zeros(model.nbody, dtype=bool)
    in_subtree[root_body_id] = True
    # Bodies are stored parents-first, so one forward pass propagates membership down the tree.
    for body in range(root_body_id + 1, model.nbody):
        if in_subtree[model.body_parentid[body]]:
            in_subtree[body] = True
    return in_subtree[model.geom_bodyid]
