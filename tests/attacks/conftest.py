"""Fixtures for the attack tests; the fakes themselves live in attack_fakes.py."""

import pytest
import torch
from attack_fakes import FakeVictim, FramePool

torch.set_num_threads(1)


@pytest.fixture
def victim():
    return FakeVictim()


@pytest.fixture
def two_camera_victim():
    return FakeVictim(cameras=("agentview", "wrist"), seed=1)


@pytest.fixture
def pool():
    return FramePool()
