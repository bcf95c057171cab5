"""tools/rockdem predict on small specimens: the direct-shear series and the beam run on a set,
and predict-<set>.json holds the peaks per normal stress, their envelope and the beam's peak
notch stress, beside the reference set's committed predictions."""
import json
import math

from rockdem_tools import predict

SMALL_BEAM = {"notch_h": 1e-3, "dsig": 2e4, "chunk": 2000, "dumpevery": 20000,
              "maxsteps": 400000}


def test_predict_small(tmp_path):
    rec = predict.predict("sulfaset-clumped", tmp_path / "p", width=0.0127, sigmas="0.5,1.0",
                          beam_L=0.03, beam_h=0.008, beam_vars=SMALL_BEAM,
                          results_dir=tmp_path / "res", quiet=True)
    on_disk = json.loads((tmp_path / "res" / "predict-sulfaset-clumped.json").read_text())
    assert on_disk == json.loads((tmp_path / "p" / "predict-sulfaset-clumped.json").read_text())
    assert [p["sigma_n_MPa"] for p in rec["peaks"]] == [0.5, 1.0]
    t = [p["peak_shear_MPa"] for p in rec["peaks"]]
    assert 0 < t[0] < t[1], t            # a higher normal stress holds more shear
    # two points: the line through them
    phi = math.degrees(math.atan((t[1] - t[0]) / 0.5))
    assert rec["phi_deg"] == on_disk["phi_deg"] and abs(rec["phi_deg"] - phi) < 1e-6
    assert rec["c_MPa"] > 0
    assert rec["peak_notch_stress_MPa"] > 0
    assert "dilation_onset_MPa" in rec
    ref = rec["reference_set"]
    assert ref["set"] == "sulfaset-clumped" and len(ref["direct_shear"]["peaks"]) == 7
    assert ref["beam"]["peak_notch_stress_MPa"] > 0
    for f in ("direct-shear/report.md", "direct-shear/envelope.png", "beam/beam.json",
              "beam/beam.md"):
        assert (tmp_path / "p" / f).is_file(), f
