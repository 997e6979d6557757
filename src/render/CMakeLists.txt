# Render: off-screen figures (OSMesa). Being written (issue 3).
