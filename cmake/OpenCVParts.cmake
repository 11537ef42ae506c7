# Imported targets OpenCV::<part> for the OpenCV modules zsonbench uses, found
# from Debian's per-module -dev packages (libopencv-core-dev, ...). Debian puts
# OpenCVConfig.cmake only in the libopencv-dev metapackage, which pulls in every
# module (VTK included); the per-module packages are enough.
find_path(ZSN_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(part IN ITEMS core imgproc imgcodecs videoio)
  find_library(ZSN_OPENCV_${part}_LIBRARY opencv_${part})
  if(ZSN_OPENCV_${part}_LIBRARY AND NOT TARGET OpenCV::${part})
    add_library(OpenCV::${part} UNKNOWN IMPORTED)
    set_target_properties(OpenCV::${part} PROPERTIES
      IMPORTED_LOCATION ${ZSN_OPENCV_${part}_LIBRARY}
      INTERFACE_INCLUDE_DIRECTORIES ${ZSN_OPENCV_INCLUDE_DIR})
  endif()
endforeach()
foreach(part IN ITEMS core imgproc imgcodecs)
  if(NOT TARGET OpenCV::${part})
    message(FATAL_ERROR "OpenCV module ${part} not found: run .ci/install")
  endif()
endforeach()
