periSlide_add_application(pdStudy DEPENDS studies core)
