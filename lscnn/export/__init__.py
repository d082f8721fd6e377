"""Export trained checkpoints to self-describing ONNX files (needs torch and onnx)."""
