#include "gather/final_gather/final_gather.h"  // deliberate: screen/ takes only costs.h
