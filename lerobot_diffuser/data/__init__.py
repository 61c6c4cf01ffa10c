"""Scripted multimodal experts and `lerobot-diffuser-collect` (collection into LeRobotDataset v3)."""
