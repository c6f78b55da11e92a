# benchmarks come with the segmentation stages
