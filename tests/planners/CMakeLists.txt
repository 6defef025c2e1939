# Planner tests (two-disc coordination, later the picker MotionOracle).
