"""Demonstrations: LIBERO HDF5 files and the frame/action batches built from them."""

from edpa.data.dataset import DemoDataset, resize_frames
from edpa.data.demos import (CAMERA_KEYS, DemoEpisode, DemoFile, DemoFileError, demo_files, demo_path, read_demo_file,
                             write_demo_file)

__all__ = ["DemoDataset", "resize_frames", "CAMERA_KEYS", "DemoEpisode", "DemoFile", "DemoFileError", "demo_files",
           "demo_path", "read_demo_file", "write_demo_file"]
