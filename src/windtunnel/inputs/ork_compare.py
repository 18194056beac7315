def compare_with_openrocket(result):
    return result
