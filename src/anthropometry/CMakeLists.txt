target_sources(ridersim PRIVATE paper_table.cpp scaling.cpp segment.cpp segment_table.cpp skeleton.cpp
               standing_posture.cpp)
