hydrolink_test(test_load_world unit)
