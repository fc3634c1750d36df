"""Self-contained HTML reports of results, and the replay of the inputs they embed."""
