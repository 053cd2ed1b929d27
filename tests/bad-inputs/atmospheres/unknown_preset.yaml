preset: volcanic
