# service/serving
