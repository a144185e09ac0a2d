import torch
from tensordict import TensorDict

from ilrl.envs import DoorsEnv
from ilrl.envs.render import render_doors
from ilrl.experts import DoorsExpert


def test_render_gif_and_png_strip(tmp_path):
    env = DoorsEnv(batch_size=2)
    td = env.reset(TensorDict({"start_column": torch.tensor([0, 9])}, [2]))
    rollout = env.rollout(32, DoorsExpert(), auto_reset=False, tensordict=td)
    gif = render_doors(rollout, tmp_path / "episode.gif")
    png = render_doors(rollout, tmp_path / "strip.png", every=4)
    assert gif.stat().st_size > 0 and png.stat().st_size > 0
    import imageio.v3 as iio

    strip = iio.imread(png)
    frames = 9  # reset frame + 32 steps, every 4th: 0, 4, ..., 32
    assert strip.shape == (15 * 12, frames * 15 * 12 + (frames - 1) * 6, 3)
    # the agent (red) ends on the goal of start column 0: (0, 14), the strip's last frame
    last = strip[:, -15 * 12 :]
    assert tuple(last[6, 14 * 12 + 6]) == (210, 40, 40)
    assert iio.imread(gif).shape[1:] == (15 * 12, 15 * 12, 3)
