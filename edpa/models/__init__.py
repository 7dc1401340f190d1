"""Victim VLA families (openvla, openvla_oft, pi0), built from configs with random init, and their parts.

`make_model(family, config)` builds one; `load_policy(directory)` reloads a saved one. See `base.VLAPolicy`
for the interface attacks and defenses may use.
"""

from edpa.models.action_tokenizer import ActionTokenizer
from edpa.models.base import VLAPolicy
from edpa.models.configuration import OpenVLAConfig, OpenVLAOFTConfig, Pi0Config, PolicyConfig
from edpa.models.modeling_openvla import OpenVLAPolicy
from edpa.models.modeling_openvla_oft import OpenVLAOFTPolicy
from edpa.models.modeling_pi0 import Pi0Policy
from edpa.models.normalization import ActionStats
from edpa.models.registry import FAMILIES, load_policy, make_config, make_model, model_class, save_untrained
from edpa.models.tokenizer import default_tokenizer, fit_tokenizer
from edpa.models.training import train_policy

__all__ = [
    "FAMILIES",
    "ActionStats",
    "ActionTokenizer",
    "OpenVLAConfig",
    "OpenVLAOFTConfig",
    "OpenVLAPolicy",
    "OpenVLAOFTPolicy",
    "Pi0Config",
    "Pi0Policy",
    "PolicyConfig",
    "VLAPolicy",
    "default_tokenizer",
    "fit_tokenizer",
    "load_policy",
    "make_config",
    "make_model",
    "model_class",
    "save_untrained",
    "train_policy",
]
