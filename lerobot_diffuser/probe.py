"""A from-scratch NumPy DDIM chunk denoiser: the worked example behind the library's sampler.

It denoises an action chunk of shape (H, A) from Gaussian noise over T DDIM steps, conditioning
every step on one fixed observation embedding, then executes the first k actions. The denoiser is
a stand-in ("actions track the observation"). This is the one inspectable version of the update
rule; `tests/test_probe.py` checks that the library's sampler (diffusers' DDIMScheduler behind
`lerobot_diffuser.policies.common.sampler.sample`) gives the same chunk for the same denoiser and
schedule.

A slip to avoid: `abar = np.linspace(0.95, 0.02, T)[::-1]` makes alpha-bar *increase* with t
(t = T-1 would be the cleanest step), the opposite of "clean -> noisy" and of DDPM/DDIM. With the
stand-in denoiser below the result happens to be the same
(the stand-in's x0 estimate is exact at any noise level), but for a real denoiser it is not. Here
alpha-bar decreases with t: index 0 is the cleanest step, T-1 the noisiest.

Run: python -m lerobot_diffuser.probe
"""

import numpy as np

H, A = 8, 2  # predict H future actions of dim A
T = 10  # DDIM denoising steps
K = 2  # execute the first k, then replan
ALPHA_BAR = np.linspace(0.95, 0.02, T)  # signal retention per step, clean (t=0) -> noisy (t=T-1)
OBSERVATION = np.array([0.6, -0.2])  # observation embedding (stand-in)


def stand_in_eps_theta(a_t: np.ndarray, t: int, observation: np.ndarray, alpha_bar: np.ndarray = ALPHA_BAR):
    """Stand-in noise predictor: the noise that would take the chunk to 'every action = observation'."""
    target = np.tile(observation, (a_t.shape[0], 1))
    return (a_t - np.sqrt(alpha_bar[t]) * target) / np.sqrt(1.0 - alpha_bar[t] + 1e-8)


def ddim_denoise_chunk(eps_theta, a_T: np.ndarray, observation: np.ndarray, alpha_bar: np.ndarray = ALPHA_BAR):
    """Deterministic DDIM (eta = 0) from a_T to a_0, conditioning every step on the same observation."""
    a_t = a_T
    for t in reversed(range(len(alpha_bar))):  # reverse chain: t = T-1 ... 0
        eps = eps_theta(a_t, t, observation)  # predict the noise, conditioned on the observation
        a0_hat = (a_t - np.sqrt(1.0 - alpha_bar[t]) * eps) / np.sqrt(alpha_bar[t])
        if t > 0:  # DDIM deterministic step toward a_{t-1}
            a_t = np.sqrt(alpha_bar[t - 1]) * a0_hat + np.sqrt(1.0 - alpha_bar[t - 1]) * eps
        else:
            a_t = a0_hat  # final step lands in action space
    return a_t


def main() -> None:
    rng = np.random.default_rng(1)
    a_T = rng.normal(size=(H, A))  # start from pure Gaussian noise
    action_chunk = ddim_denoise_chunk(stand_in_eps_theta, a_T, OBSERVATION)
    print("predicted chunk (first 3 of H):", action_chunk[:3].round(3).tolist())
    print("execute first k =", K, "actions:", action_chunk[:K].round(3).tolist())


if __name__ == "__main__":
    main()
