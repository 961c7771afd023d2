#include "timing/replay/bulk_teller.h"

namespace p5 {

void BulkTeller::tell_repeats() {
  for (SlotMemo* memo : untold_memos_) {
    listener_->on_repeats(memo->record, memo->untold);
    memo->untold = 0;
    memo->charge.tell(listener_);
  }
  untold_memos_.clear();
}

}  // namespace p5
