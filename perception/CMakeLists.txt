cgrasp_add_module(perception
  SOURCES src/Image.cpp src/PngCodec.cpp src/Camera.cpp src/CameraInfo.cpp src/LensDistortion.cpp
          src/PixelRays.cpp src/DepthSegmenter.cpp src/OcclusionMerge.cpp src/ConvexHull.cpp src/TablePlane.cpp
          src/ObjectDetector.cpp src/DepthRenderer.cpp src/Raster.cpp src/DetectionOverlay.cpp src/ArmMask.cpp
          src/SceneScript.cpp
  PUBLIC_DEPS cgrasp::scene Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp PNG::PNG)
