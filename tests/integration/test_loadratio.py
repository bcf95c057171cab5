"""fix rock/loadratio: the axial stress of an elastic bonded beam follows the vertical load
at sigma_xx = R Fv / (h t), R = 3, with stepped loading gated by the force errors."""

import numpy as np

from rockdem_tools.wall_decks import loadratio_beam_deck as beam_deck


def test_load_ratio_held_through_elastic_beam_loading(lmp):
    th = lmp(beam_deck()).thermo()
    sreq, ratio, n = th["f_lr[1]"], th["f_lr[5]"], th["f_lr[6]"]
    assert n[-1] >= 20, "the load must have been stepped up many times"
    loaded = sreq >= 5 * 2e4          # past the first few increments
    dev = np.abs(ratio[loaded] / 3.0 - 1)
    print(f"load ratio: mean {ratio[loaded].mean():.4f}, max rel dev {dev.max():.2e}, "
          f"increments {int(n[-1])}, sigma_req {sreq[-1]:.3g} Pa")
    assert dev.max() < 0.02
    # both axial walls carry the same stress (the beam is not pushed sideways)
    assert np.abs(th["f_left[10]"][loaded] / th["f_right[10]"][loaded] - 1).max() < 0.02


def test_loadratio_bad_input(lmp):
    deck = beam_deck(steps=10).replace("ratio 3.0", "ratio -3.0")
    res = lmp(deck, check=False)
    assert res.returncode != 0
    assert "Fix rock/loadratio: ratio must be > 0, got -3" in res.error_message()
    deck = beam_deck(steps=10).replace("walls left right", "walls s1 s2")
    res = lmp(deck, check=False, subdir="b")
    assert "Fix rock/loadratio: fix rock/wall s1 must use the servo mode" in res.error_message()
