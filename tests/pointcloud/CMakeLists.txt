pointshell_gtest(test_pointcloud SOURCES test_knn.cpp test_normals.cpp test_boundary.cpp test_shapes.cpp test_stages.cpp LIBS ps_pointcloud)
