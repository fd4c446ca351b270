# The interactive window program tp3 (GLFW), its runtime shader compiler and its tests.
