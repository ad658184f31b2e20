#include "guardspeed.h"

namespace guardspeed {

const char* version() { return GUARDSPEED_VERSION; }

}  // namespace guardspeed
