"""Model tests run on one CPU thread (the machine is shared)."""

from __future__ import annotations

import pytest
import torch
from model_test_utils import make_batch

torch.set_num_threads(1)


@pytest.fixture
def batch() -> dict:
    return make_batch()
