"""The training set is bound to the weights: a policy's training_set.json is the one its
manifest recorded at training time, or it is refused (issue 24)."""

import json
import shutil
from pathlib import Path

import pytest

from assure.distinct.spec import SPEC_NAME, check_bound, read_training_spec
from assure.errors import InputError
from assure.fileio import sha256_file

SHIPPED = sorted(p.parent for p in (Path(__file__).parents[2] / "policies").rglob(
    "manifest.json"))


@pytest.mark.parametrize("folder", SHIPPED, ids=lambda p: p.name)
def test_shipped_policies_record_the_set_they_were_trained_on(folder):
    manifest = json.loads((folder / "manifest.json").read_text())
    digest = sha256_file(folder / "training_set.json")
    # The files list was written at training time, before this record was added to it.
    assert manifest["training_set"]["sha256"] == digest == manifest["files"]["training_set.json"]
    assert [s["seed"] for s in manifest["training_set"]["streams"]] == \
        manifest["seeds"]["lessons"]
    assert check_bound(folder) == folder / "training_set.json"


def test_training_writes_the_record(mlp_policy):
    manifest = json.loads((mlp_policy / "manifest.json").read_text())
    assert manifest["training_set"]["sha256"] == sha256_file(mlp_policy / "training_set.json")


def test_a_training_set_copied_from_another_policy_is_refused(mlp_policy, lstm_policy,
                                                              tmp_path, run_cli):
    folder = tmp_path / "tiny"
    shutil.copytree(mlp_policy, folder)
    shutil.copy(lstm_policy / "training_set.json", folder / "training_set.json")
    with pytest.raises(InputError, match="not the training set this policy was trained on"):
        read_training_spec(folder)
    from assure.world.sampling import sample_layouts
    from assure.world.suite import save_suite

    save_suite(tmp_path / "test.json", sample_layouts((12, 12), 10, 3, 1).layouts())
    bad = run_cli("distinct", "--train", str(folder), "--test", str(tmp_path / "test.json"))
    assert bad.code == 2 and "not the training set" in bad.err


def test_a_manifest_without_the_record_is_refused(mlp_policy, tmp_path):
    folder = tmp_path / "tiny"
    shutil.copytree(mlp_policy, folder)
    manifest = json.loads((folder / "manifest.json").read_text())
    del manifest["training_set"]
    (folder / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(InputError, match="no training_set record"):
        check_bound(folder)


def test_the_campaign_refuses_a_candidate_with_a_copied_training_set(mlp_policy, lstm_policy,
                                                                      tmp_path):
    import sys

    from assure.campaign.run import run_campaign

    sys.path.insert(0, str(Path(__file__).parents[1] / "gate"))
    from conftest import write_project

    root = tmp_path / "project"
    config = write_project(root, mlp_policy)
    tiny = root / "policies" / "tiny"
    shutil.copy(lstm_policy / "training_set.json", tiny / SPEC_NAME)
    # As a forger would: the manifest's file list re-hashed, so the policy still loads.
    manifest = json.loads((tiny / "manifest.json").read_text())
    manifest["files"][SPEC_NAME] = sha256_file(tiny / SPEC_NAME)
    (tiny / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(InputError, match="not the training set this policy was trained on"):
        run_campaign(config, out=root / "out")
