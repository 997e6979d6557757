// placeholder (lead recreated it so the tree configures; the render helper's CMakeLists replaces it)
