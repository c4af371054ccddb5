#include "blocks/plants/pmdc_constants.h"

namespace blocksim {

Parameters PaperMotorParameters() {
  return {{"R", 0.1557}, {"L", 0.82},   {"Kb", 1.185}, {"Kt", 1.1882},
          {"J", 0.2752}, {"b", 0.3922}, {"N", 3.0}};
}

}  // namespace blocksim
