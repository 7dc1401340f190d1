"""Patch files: safetensors round trip, PNG previews, and refusal of anything else."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
import torch
from PIL import Image
from safetensors.torch import save_file

from edpa.attacks.patch import PatchFileError, load_patches, patch_png_path, save_patches

torch.set_num_threads(1)


@pytest.fixture
def patches():
    g = torch.Generator().manual_seed(0)
    return {"agentview": torch.rand(3, 7, 7, generator=g), "wrist": torch.rand(3, 5, 6, generator=g)}


def test_round_trip_keeps_values_metadata_and_writes_pngs(tmp_path, patches):
    path = tmp_path / "sub" / "edpa.safetensors"
    metadata = {"method": "edpa", "victim": "openvla-spatial", "seed": "3"}
    written = save_patches(path, patches, metadata)
    assert written[0] == path and len(written) == 3
    loaded, meta = load_patches(path)
    assert meta == metadata
    assert set(loaded) == set(patches)
    for camera, patch in patches.items():
        assert torch.equal(loaded[camera], patch) and loaded[camera].dtype == torch.float32
        png = np.asarray(Image.open(patch_png_path(path, camera)))
        assert png.shape == (patch.shape[1], patch.shape[2], 3) and png.dtype == np.uint8
        expected = (patch.permute(1, 2, 0) * 255).round().to(torch.uint8).numpy()
        assert np.array_equal(png, expected)
    # Atomic writes leave no temp files behind.
    assert sorted(p.name for p in path.parent.iterdir()) == [
        "edpa.agentview.png", "edpa.safetensors", "edpa.wrist.png"]


def test_overwrite_replaces_the_file(tmp_path, patches):
    path = tmp_path / "p.safetensors"
    save_patches(path, patches, {"v": "1"}, png=False)
    save_patches(path, {"agentview": torch.zeros(3, 2, 2)}, {"v": "2"}, png=False)
    loaded, meta = load_patches(path)
    assert meta == {"v": "2"} and list(loaded) == ["agentview"] and torch.equal(loaded["agentview"], torch.zeros(3, 2, 2))


def test_loads_a_file_whose_header_length_starts_with_the_pickle_byte(tmp_path, patches):
    # Found in a real run: a random patch's 640-byte (0x280) header starts the file with 0x80 0x02, as a pickle.
    path = tmp_path / "p.safetensors"
    for padding in range(256):
        save_patches(path, patches, {"method": "random", "note": "x" * padding}, png=False)
        if path.read_bytes()[0] == 0x80:
            break
    assert path.read_bytes()[:1] == b"\x80"
    loaded, meta = load_patches(path)
    assert meta["method"] == "random" and torch.equal(loaded["wrist"], patches["wrist"])


def test_refuses_a_pickle_without_unpickling_it(tmp_path, monkeypatch):
    path = tmp_path / "evil.safetensors"
    with open(path, "wb") as handle:
        pickle.dump({"agentview": torch.rand(3, 4, 4)}, handle)
    monkeypatch.setattr(pickle, "loads", lambda *a, **k: pytest.fail("unpickled"))
    with pytest.raises(PatchFileError, match="pickle"):
        load_patches(path)


def test_refuses_torch_save_output(tmp_path):
    path = tmp_path / "patch.pt"
    torch.save({"agentview": torch.rand(3, 4, 4)}, path)
    with pytest.raises(PatchFileError, match="not a safetensors patch file"):
        load_patches(path)


@pytest.mark.parametrize("content", [b"", b"{}", b"\x05\x00\x00\x00\x00\x00\x00\x00[1,2]", b"\xff" * 64])
def test_refuses_non_safetensors_bytes(tmp_path, content):
    path = tmp_path / "junk.safetensors"
    path.write_bytes(content)
    with pytest.raises(PatchFileError):
        load_patches(path)


def test_refuses_truncated_file(tmp_path, patches):
    path = tmp_path / "p.safetensors"
    save_patches(path, patches, png=False)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) - 40])
    with pytest.raises(PatchFileError):
        load_patches(path)


@pytest.mark.parametrize(
    "tensor, message",
    [
        (torch.rand(1, 4, 4), r"expected \[3, h, w\]"),
        (torch.rand(4, 4), r"expected \[3, h, w\]"),
        (torch.rand(3, 4, 4, 1), r"expected \[3, h, w\]"),
        (torch.full((3, 4, 4), float("nan")), "NaN"),
        (torch.full((3, 4, 4), float("inf")), "NaN or infinite"),
        (torch.rand(3, 4, 4) * 2.0, r"outside \[0, 1\]"),
        (-torch.rand(3, 4, 4) - 0.1, r"outside \[0, 1\]"),
        (torch.randint(0, 255, (3, 4, 4), dtype=torch.uint8), "floating-point"),
    ],
)
def test_refuses_bad_tensors_in_a_valid_safetensors_file(tmp_path, tensor, message):
    path = tmp_path / "bad.safetensors"
    save_file({"agentview": tensor.contiguous()}, str(path))
    with pytest.raises(PatchFileError, match=message):
        load_patches(path)


def test_refuses_missing_and_empty_files(tmp_path):
    with pytest.raises(PatchFileError, match="does not exist"):
        load_patches(tmp_path / "missing.safetensors")
    path = tmp_path / "empty.safetensors"
    save_file({}, str(path))
    with pytest.raises(PatchFileError, match="no patches"):
        load_patches(path)


def test_save_refuses_bad_patches_and_metadata(tmp_path):
    path = tmp_path / "p.safetensors"
    with pytest.raises(PatchFileError, match="outside"):
        save_patches(path, {"agentview": torch.rand(3, 4, 4) + 2})
    with pytest.raises(PatchFileError, match="channels"):
        save_patches(path, {"agentview": torch.rand(4, 4, 4)})
    with pytest.raises(PatchFileError, match="str to str"):
        save_patches(path, {"agentview": torch.rand(3, 4, 4)}, {"seed": 3})
    with pytest.raises(PatchFileError, match="camera name"):
        save_patches(path, {"../x": torch.rand(3, 4, 4)})
    with pytest.raises(PatchFileError, match="no patches"):
        save_patches(path, {})
    assert not path.exists() and list(tmp_path.iterdir()) == []
