"""edpa.attacks.base: seeds per random stream and the device choice every attack and the defense share."""

from __future__ import annotations

import pytest
import torch

from edpa.attacks.base import derive_seed, resolve_device


def test_derive_seed_separates_streams_and_repeats():
    assert derive_seed(0, "patch") == derive_seed(0, "patch")
    assert derive_seed(0, "patch") != derive_seed(0, "frames")
    assert derive_seed(0, "patch") != derive_seed(1, "patch")
    with pytest.raises(TypeError, match="seed must be an int"):
        derive_seed(True, "patch")


def test_cpu_is_taken_as_asked(capsys):
    assert resolve_device("cpu") == torch.device("cpu")
    assert capsys.readouterr().err == ""


def test_cuda_without_a_gpu_falls_back_to_cpu_and_says_so(monkeypatch, capsys):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    assert resolve_device("cuda") == torch.device("cpu")
    assert "cuda requested but torch sees no CUDA device; running on cpu" in capsys.readouterr().err


def test_cuda_is_used_when_present(monkeypatch):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    assert resolve_device("cuda") == torch.device("cuda")
