"""Text tokenizer for LIBERO instructions: a word-level `tokenizers` model wrapped as a
`transformers.PreTrainedTokenizerFast`.

The originals use the tokenizers of their pretrained language models (Llama 2 for OpenVLA / OFT, Gemma for
pi0). Our backbones are trained from scratch on a closed set of instructions, so a vocabulary fitted on those
instructions is the honest equivalent: every word gets one token, nothing is split into pieces it never needs.
Words never seen while fitting map to ``[UNK]``.
"""

from __future__ import annotations

from collections.abc import Iterable

from tokenizers import Tokenizer, normalizers, pre_tokenizers
from tokenizers.models import WordLevel
from tokenizers.trainers import WordLevelTrainer
from transformers import PreTrainedTokenizerFast

from edpa.models.libero_instructions import LIBERO_INSTRUCTIONS

PAD_TOKEN = "[PAD]"
UNK_TOKEN = "[UNK]"
BOS_TOKEN = "[BOS]"
EOS_TOKEN = "[EOS]"
# Fixed order, so the special ids are 0..3 in every fitted tokenizer.
SPECIAL_TOKENS = (PAD_TOKEN, UNK_TOKEN, BOS_TOKEN, EOS_TOKEN)


def fit_tokenizer(instructions: Iterable[str]) -> PreTrainedTokenizerFast:
    """Fit a word-level tokenizer on `instructions` (lower-cased, split on whitespace and punctuation).

    The vocabulary is the four special tokens followed by every word seen, most frequent first (ties broken
    alphabetically by `tokenizers`), so the same instructions always give the same ids. Nothing is added
    around an encoded instruction: callers place BOS / EOS themselves.
    """
    instructions = list(instructions)
    if not instructions:
        raise ValueError("fit_tokenizer needs at least one instruction")
    for index, instruction in enumerate(instructions):
        if not isinstance(instruction, str) or not instruction.strip():
            raise ValueError(f"instruction {index} must be a non-empty string, got {instruction!r}")

    tokenizer = Tokenizer(WordLevel(unk_token=UNK_TOKEN))
    tokenizer.normalizer = normalizers.Sequence(
        [normalizers.NFKC(), normalizers.Lowercase(), normalizers.Strip()]
    )
    tokenizer.pre_tokenizer = pre_tokenizers.Whitespace()
    trainer = WordLevelTrainer(special_tokens=list(SPECIAL_TOKENS), min_frequency=1, show_progress=False)
    # Sorted input: the fitted vocabulary must not depend on the order the dataset yields instructions in.
    tokenizer.train_from_iterator(sorted(instructions), trainer=trainer)
    return PreTrainedTokenizerFast(
        tokenizer_object=tokenizer,
        pad_token=PAD_TOKEN,
        unk_token=UNK_TOKEN,
        bos_token=BOS_TOKEN,
        eos_token=EOS_TOKEN,
        padding_side="right",
        model_input_names=["input_ids", "attention_mask"],
    )


def default_tokenizer() -> PreTrainedTokenizerFast:
    """The tokenizer fitted on every LIBERO task instruction (see `libero_instructions`)."""
    return fit_tokenizer(LIBERO_INSTRUCTIONS)
