# Agent modules (perception, mapping, sbert, diffusion, eam, reasoning, planning,
# policies) are added here as their issues land.
