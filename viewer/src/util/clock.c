#include "clock.h"

#include "bumpview.h"

double bv_now_ms(void)
{
    return bvi_now_ms();
}
