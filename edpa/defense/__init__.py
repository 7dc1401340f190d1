"""Defenses: adversarial fine-tuning of the visual encoder (the paper's Algorithm 1)."""

from edpa.defense.adversarial_finetune import (
    TRAINABLE,
    AdversarialFinetune,
    EncoderFileError,
    FinetuneResult,
    adversarial_finetune,
    encoder_alignment_loss,
    load_defended,
    load_encoder,
    patch_reset_due,
    save_encoder,
)

__all__ = [
    "TRAINABLE",
    "AdversarialFinetune",
    "EncoderFileError",
    "FinetuneResult",
    "adversarial_finetune",
    "encoder_alignment_loss",
    "load_defended",
    "load_encoder",
    "patch_reset_due",
    "save_encoder",
]
